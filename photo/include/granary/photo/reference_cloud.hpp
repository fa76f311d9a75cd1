// The reference point cloud the network is registered to: a simulated terrestrial or
// mobile-mapping scan of the scene (stations casting a regular angular grid, range noise).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "granary/photo/network.hpp"
#include "granary/sim/embree_scene.hpp"

namespace granary::photo {

struct ReferenceScanSettings {
  std::vector<Eigen::Vector3d> stations_m;
  Eigen::Vector3d look_at_m = Eigen::Vector3d::Zero();  // centre of each station's window
  double half_angle_deg = 30.0;  // the window's half width about the look direction (<= 45: one cube face)
  bool full_sphere = false;      // six cube faces instead of one window
  double angular_step_rad = 2e-3;
  double range_noise_m = 0.005;  // ScanStation2 and VMX-250 range accuracy (the paper's Table 1)
  double max_range_m = 60.0;
  std::uint64_t seed = 1;
};

// The presets' scanners: a static terrestrial scan of the target (close range), a mobile-mapping
// run along the hall (uav).
ReferenceScanSettings reference_scan_settings(const NetworkSettings& network);

// Every hit of every station, in world coordinates; same settings, same points.
std::vector<Eigen::Vector3d> simulate_reference_scan(const ReferenceScanSettings& settings,
                                                     const sim::RayCaster& caster);

}  // namespace granary::photo
