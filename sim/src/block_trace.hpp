// One block of beams as the casting loop's steps hand it on: the beams in the sensor frame and
// the hits Embree returns for them, shared by the still-sensor path (lidar_simulator.cpp) and
// the general echo path (general_echo_path.cpp).
#pragma once

#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "packet_kernel.hpp"

namespace granary::sim::detail {

// A block's beams (sensor frame; BeamGenerator's arrays), every array readable up to the next
// multiple of kPacket: lanes past the block's last beam hold a harmless unit direction.
struct BlockBeams {
  float *dx, *dy, *dz, *time;
  std::uint16_t* ring;
};

// A traced block's hits, kept for the single-echo path's physics (its PacketLanes).
struct BlockHits {
  float *t, *ng_x, *ng_y, *ng_z, *dir_x, *dir_y, *dir_z;
  unsigned *geom, *prim;
};

// Keeps the hits of the packet at beam `at` of the block.
__attribute__((always_inline)) inline void keep_hits(const RTCRayHit16& rh, BlockHits& hits, int at) {
  std::memcpy(hits.t + at, rh.ray.tfar, sizeof(rh.ray.tfar));
  std::memcpy(hits.ng_x + at, rh.hit.Ng_x, sizeof(rh.hit.Ng_x));
  std::memcpy(hits.ng_y + at, rh.hit.Ng_y, sizeof(rh.hit.Ng_y));
  std::memcpy(hits.ng_z + at, rh.hit.Ng_z, sizeof(rh.hit.Ng_z));
  std::memcpy(hits.dir_x + at, rh.ray.dir_x, sizeof(rh.ray.dir_x));
  std::memcpy(hits.dir_y + at, rh.ray.dir_y, sizeof(rh.ray.dir_y));
  std::memcpy(hits.dir_z + at, rh.ray.dir_z, sizeof(rh.ray.dir_z));
  std::memcpy(hits.geom + at, rh.hit.geomID, sizeof(rh.hit.geomID));
  std::memcpy(hits.prim + at, rh.hit.primID, sizeof(rh.hit.primID));
}

}  // namespace granary::sim::detail
