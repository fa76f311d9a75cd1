// The general echo path: a block that the still-sensor path does not take (a moving sensor,
// angular jitter, the sub-rays of a divergent beam, dust), traced packet by packet from each
// beam's own world ray.
#pragma once

#include <embree3/rtcore.h>

#include <cstddef>

#include "block_trace.hpp"
#include "granary/core/lidar_point.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_simulator.hpp"

namespace granary::sim::detail {

// Traces beams [first_beam, first_beam + count) of the scan, whose beams are `beams`, in packets
// `rh` (its read-only fields set). A single-echo scan keeps each packet's hits in `hits`, for its
// packet path; any other writes the block's points at `out` (room for count x echoes_per_beam)
// in scan order and returns how many it wrote.
std::size_t trace_general_block(const RayCaster& caster, const ScanRequest& request, const ScanSetup& s,
                                const BlockBeams& beams, std::size_t first_beam, std::size_t count, RTCRayHit16& rh,
                                BlockHits& hits, core::LidarPoint* out);

}  // namespace granary::sim::detail
