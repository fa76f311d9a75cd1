// The LiDAR rig's merged scans as the imagery network's reference: the robot stands at a few
// stations in the scene, each sensor's frame is simulated through its true extrinsic, and the
// points are merged into the world through the extrinsics being judged (truth, or an estimate
// such as a granary run's extrinsics_est.yaml). A calibration error then distorts the reference
// the way it distorts the robot's map, and the imagery registered to it shows it.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "granary/core/extrinsics.hpp"
#include "granary/photo/network.hpp"
#include "granary/scenes/scene.hpp"
#include "granary/sim/embree_scene.hpp"
#include "granary/sim/rig.hpp"

namespace granary::photo {

struct RigReferenceSettings {
  sim::Rig rig = sim::default_rig();               // the truth of every mount
  std::string rig_source = "default";              // the experiment file the rig came from, for the report
  std::vector<Eigen::Isometry3d> T_world_base;     // one frame of every sensor at each station
  core::Extrinsics merged_with;                    // no sensors: merged at the truth
  std::string extrinsics_source = "truth";         // what merged_with was read from, for the report
  std::uint64_t seed = 1;

  // Throws core::ConfigError (source: extrinsics_source) when merged_with is not empty and lacks
  // a sensor of the rig.
  void validate() const;
};

// The presets' stations on the warehouse-equipment grain: close range, two in front of the
// target on the cameras' side, each facing it; uav, five along the hall's axis, facing along it.
std::vector<Eigen::Isometry3d> rig_stations(const NetworkSettings& network);

// Every return of every sensor at every station, in world coordinates; the same settings give
// the same points.
std::vector<Eigen::Vector3d> simulate_rig_reference(const RigReferenceSettings& settings,
                                                    const sim::RayCaster& caster, const scenes::Scene& scene);

// The largest range-noise sigma of the rig's sensors at RANGE_M: what the plane fits must allow.
double rig_range_sigma_m(const sim::Rig& rig, double range_m);

}  // namespace granary::photo
