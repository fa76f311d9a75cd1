// A simulated imagery network in a warehouse scene: the cameras' true poses and interior, and the
// tie and check points seen in at least three images through Embree, with their image
// observations (pixel noise, gross mismatches) and the neighbours that span each tie plane.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "granary/photo/camera.hpp"
#include "granary/scenes/scene.hpp"
#include "granary/sim/embree_scene.hpp"

namespace granary::photo {

enum class NetworkPreset { kCloseRange, kUav };
std::string to_string(NetworkPreset preset);

struct NetworkSettings {
  NetworkPreset preset = NetworkPreset::kCloseRange;
  int image_count = 14;         // the paper's close-range network (Table 1)
  double distance_min_m = 4.0;  // close range: camera to target; uav: height above the grain
  double distance_max_m = 6.0;
  double max_range_m = 9.0;  // tie points farther from the image they are found in are left out
  Eigen::Vector3d target_m = Eigen::Vector3d(16.0, -4.0, 1.1);  // the machinery of warehouse-equipment
  Camera camera;                                                // the true camera
  double truth_k4 = 0.0;  // an r^8 radial term the adjusted model lacks (0: the same model)
  int tie_point_count = 300;
  int check_point_count = 100;
  int min_images = 3;
  // The least share of tie points on steep faces (more than 45 degrees from level): the cloud's
  // datum needs planes of every orientation, and a nadir block sees mostly the floor.
  double steep_fraction = 0.0;
  double incidence_limit_deg = 70.0;    // between the viewing ray and the surface normal
  double pixel_noise_px = 0.5;          // sigma of each image coordinate
  double gross_fraction = 0.05;         // tie points with one mismatched image
  double gross_shift_px = 20.0;         // how far a mismatch lands from the true match
  double tie_plane_offset_gsd = 100.0;  // neighbours spanning the tie plane, in ground samples
  std::uint64_t seed = 1;

  // Throws core::ConfigError naming the field for a value out of range.
  void validate() const;
};

// The paper's two networks (Table 1) in the warehouse-equipment scene.
NetworkSettings preset_settings(NetworkPreset preset);

struct Observation {
  int image = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // of the tie point itself
  Eigen::Vector2d neighbours[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

struct TiePoint {
  Eigen::Vector3d truth_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d neighbours_truth_m[2];              // on the same plane, along two direction vectors
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // true surface normal
  std::vector<Observation> observations;
  bool gross = false;  // one observation is a mismatch
};

struct Network {
  NetworkSettings settings;
  Camera camera;                                  // truth
  std::vector<Eigen::Isometry3d> T_world_camera;  // truth, one per image
  std::vector<TiePoint> tie_points;
  std::vector<TiePoint> check_points;  // held out of the adjustment
  double gsd_m = 0.0;                  // at the network's mean distance
};

// The true camera poses of the settings' layout (convergent arc or grid).
std::vector<Eigen::Isometry3d> network_poses(const NetworkSettings& settings);

// Simulates the network: same settings and scene, same numbers.
Network simulate_network(const NetworkSettings& settings, const sim::RayCaster& caster, const scenes::Scene& scene);

// The true pixel of a point, with the simulation's extra radial term.
bool true_pixel(const Network& network, int image, const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel);

}  // namespace granary::photo
