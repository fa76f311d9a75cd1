// The simulation is not what biases the registrations: with every noise source off, each return
// of every catalogue model lies on the plane of the face it hit under the true pose.
#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/pose.hpp"
#include "granary/scenes/scene_yaml.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "granary/sim/lidar_simulator.hpp"

namespace granary::sim {
namespace {

LidarModel noise_free(LidarModel model) {
  model.physics.range_noise_sigma_m = 0.0;
  model.physics.range_noise_per_m = 0.0;
  model.physics.angular_jitter_sigma_rad = 0.0;
  model.physics.beam_divergence_rad = 0.0;  // sub-rays would mix faces into one return
  model.physics.dust_rate_per_m = 0.0;
  return model;
}

TEST(NoiseFreePlanesTest, EveryModelsReturnsLieOnTheirFacesPlaneToATenthOfAMillimetre) {
  const scenes::SceneSpec spec = scenes::preset_scene("warehouse-equipment");
  const scenes::Scene scene = scenes::build_scene(spec);
  const RayCaster caster(scene);
  // The default rig's top and (pitched, off-centre) front mounts on the preset's robot position.
  const Eigen::Isometry3d T_world_base = core::make_pose({6.0, -2.0, 0.0}, {0.0, 0.0, 0.0});
  const std::vector<Eigen::Isometry3d> mounts = {core::make_pose({0.0, 0.0, 1.9}, {0.0, 0.0, 0.0}),
                                                 core::make_pose({0.7, 0.0, 1.0}, {0.0, 0.0873, 0.0})};
  for (const std::string& name : lidar_model_names()) {
    for (std::size_t m = 0; m < mounts.size(); ++m) {
      ScanRequest request;
      request.model = noise_free(*lidar_model_by_name(name));
      request.T_world_sensor = T_world_base * mounts[m];
      request.T_base_sensor = mounts[m];
      request.noise_seed = 3;
      const core::Scan scan = simulate_scan(caster, scene, request);
      std::size_t on_planes = 0;
      double worst_m = 0.0;
      for (const auto& p : scan) {
        if (p.plane_id < 0) continue;
        ++on_planes;
        const Eigen::Vector3d world = request.T_world_sensor * Eigen::Vector3d(p.x, p.y, p.z);
        worst_m = std::max(worst_m, std::abs(scene.planes()[p.plane_id].signed_distance(world)));
      }
      EXPECT_GT(on_planes, scan.size() / 2) << name << ", mount " << m;
      EXPECT_LT(worst_m, 1e-4) << name << ", mount " << m << ": " << on_planes << " points on planes";
    }
  }
}

}  // namespace
}  // namespace granary::sim
