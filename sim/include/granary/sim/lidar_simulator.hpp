// Simulates one LiDAR scan in a scene: generates the model's beams in scan order, traces them in
// coherent Embree packets in parallel, and turns hits into returns (physics of lidar_physics.hpp)
// in the sensor frame, each carrying the truth of the face it hit.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "granary/core/lidar_point.hpp"
#include "granary/core/motion.hpp"
#include "granary/scenes/scene.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/lidar_model.hpp"

namespace granary::sim {

// Which implementations run the common single-echo packet path and the Risley beam directions:
// kAuto takes the AVX-512 ones where the CPU has it (avx512_available()), kScalar the portable
// ones. Both give the same cloud bit for bit; kScalar is there to show it (tests) and to time the
// difference (benchmarks).
enum class Simd { kAuto, kScalar };
bool avx512_available();

struct ScanRequest {
  LidarModel model;
  AzimuthWindow window;
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();  // at the start of the scan
  // Robot motion during the scan; each point is then in the sensor frame of its firing time.
  core::BaseMotion motion;
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();  // where the motion applies
  std::uint64_t noise_seed = 0;                                     // the seed of this scan's random stream
  Simd simd = Simd::kAuto;
};

// Beams that miss, drop out, or return outside [min_range, range limit] produce no point. The
// scan is a pure function of the request: bit-identical for any thread count.
core::Scan simulate_scan(const RayCaster& caster, const scenes::Scene& scene, const ScanRequest& request);
// The same into `scan`, reusing its memory: a sensor stream simulated frame after frame.
void simulate_scan_into(const RayCaster& caster, const scenes::Scene& scene, const ScanRequest& request,
                        core::Scan& scan);

}  // namespace granary::sim
