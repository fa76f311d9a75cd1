// The LiDAR rig's merged scans as the imagery reference: at the truth the returns lie on the
// scene; at other extrinsics each sensor's returns move rigidly, by exactly the error.
#include "granary/photo/rig_reference.hpp"

#include <gtest/gtest.h>

#include "../config_error_of.hpp"
#include "granary/core/pose.hpp"
#include "granary/photo/photo_experiment.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::photo {
namespace {

const scenes::Scene& warehouse() {
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  return scene;
}

// The close-range stations with noise-free sensors: each return is where its beam meets the mesh.
RigReferenceSettings noise_free_close_range() {
  RigReferenceSettings s;
  s.T_world_base = rig_stations(preset_settings(NetworkPreset::kCloseRange));
  for (auto& mount : s.rig.sensors) {
    mount.model.physics.range_noise_sigma_m = 0.0;
    mount.model.physics.range_noise_per_m = 0.0;
    mount.model.physics.angular_jitter_sigma_rad = 0.0;
  }
  return s;
}

core::Extrinsics truth_of(const sim::Rig& rig) {
  core::Extrinsics x;
  for (const auto& mount : rig.sensors) x.sensors.push_back({mount.name, mount.T_base_sensor});
  return x;
}

TEST(RigReference, AtTheTruthEveryReturnLiesOnTheScene) {
  const RigReferenceSettings s = noise_free_close_range();
  const sim::RayCaster caster(warehouse());
  const std::vector<Eigen::Vector3d> cloud = simulate_rig_reference(s, caster, warehouse());
  ASSERT_GT(cloud.size(), 10000u);
  // Cast again from every sensor's true origin towards every return: the mesh is met there. Each
  // return is tried from every origin of the rig and must fit one of them.
  std::vector<Eigen::Vector3d> origins;
  for (const auto& T_world_base : s.T_world_base)
    for (const auto& mount : s.rig.sensors) origins.push_back((T_world_base * mount.T_base_sensor).translation());
  std::size_t off = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 37) {
    bool on = false;
    for (const Eigen::Vector3d& o : origins) {
      sim::Ray ray;
      ray.origin = o.cast<float>();
      const Eigen::Vector3d d = cloud[i] - o;
      ray.direction = d.normalized().cast<float>();
      std::vector<sim::RayHit> hit;
      caster.cast({ray}, hit);
      on = on || (hit[0].hit && std::abs(hit[0].range_m - d.norm()) < 2e-3);
    }
    off += !on;
  }
  EXPECT_EQ(off, 0u);
}

TEST(RigReference, AnExtrinsicErrorMovesThatSensorsReturnsRigidly) {
  RigReferenceSettings truth = noise_free_close_range();
  truth.merged_with = truth_of(truth.rig);
  RigReferenceSettings wrong = truth;
  const Eigen::Isometry3d delta = core::make_pose({0.02, -0.03, 0.01}, {0.004, -0.01, 0.02});
  for (auto& x : wrong.merged_with.sensors) {
    if (x.sensor == "front") x.T_base_sensor = x.T_base_sensor * delta;
  }
  const sim::RayCaster caster(warehouse());
  const std::vector<Eigen::Vector3d> a = simulate_rig_reference(truth, caster, warehouse());
  const std::vector<Eigen::Vector3d> b = simulate_rig_reference(wrong, caster, warehouse());
  ASSERT_EQ(a.size(), b.size());
  // Station k's front returns move by T_world_base * (T_true * delta * T_true^-1) * T_world_base^-1.
  const Eigen::Isometry3d T_true = truth.rig.sensor("front").T_base_sensor;
  std::size_t moved = 0, unexplained = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    ++moved;
    bool explained = false;
    for (const auto& T_world_base : truth.T_world_base) {
      const Eigen::Isometry3d G = T_world_base * T_true * delta * T_true.inverse() * T_world_base.inverse();
      explained = explained || (G * a[i] - b[i]).norm() < 1e-9;
    }
    unexplained += !explained;
  }
  EXPECT_EQ(unexplained, 0u);
  // As many returns moved as the front sensor gives alone.
  RigReferenceSettings front_only = truth;
  front_only.rig.sensors = {truth.rig.sensor("front")};
  EXPECT_EQ(moved, simulate_rig_reference(front_only, caster, warehouse()).size());
}

// What the rig reference is for: a calibration error of the LiDARs shows in the imagery. Raising
// every sensor 3 cm in the base frame raises the merged cloud 3 cm at every station (their
// headings turn about z), and the fine cameras, whose datum is the cloud, follow it. Seed 660,
// used by no study.
TEST(RigReference, AWholeRigRaisedRaisesTheFineCamerasWithIt) {
  PhotoExperiment at_truth = photo_experiment(NetworkPreset::kCloseRange, 660);
  at_truth.reference = ReferenceSource::kRig;
  derive_settings(&at_truth);
  PhotoExperiment raised = at_truth;
  raised.rig_reference.merged_with = truth_of(raised.rig_reference.rig);
  for (auto& x : raised.rig_reference.merged_with.sensors)
    x.T_base_sensor = Eigen::Translation3d(0.0, 0.0, 0.03) * x.T_base_sensor;
  const PhotoOutcome a = run_photo(at_truth, warehouse());
  const PhotoOutcome b = run_photo(raised, warehouse());
  ASSERT_EQ(a.fine.estimate.cameras.eops.size(), b.fine.estimate.cameras.eops.size());
  Eigen::Vector3d mean_shift = Eigen::Vector3d::Zero();
  const std::size_t n = a.fine.estimate.cameras.eops.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d ca = T_world_camera_of(a.fine.estimate.cameras.eops[i]).translation();
    const Eigen::Vector3d cb = T_world_camera_of(b.fine.estimate.cameras.eops[i]).translation();
    mean_shift += (cb - ca) / static_cast<double>(n);
  }
  EXPECT_NEAR(mean_shift.z(), 0.03, 0.003);
  EXPECT_LT(mean_shift.head<2>().norm(), 0.003);
}

TEST(RigReference, ExtrinsicsThatLackASensorOfTheRigAreRefused) {
  RigReferenceSettings s;
  s.merged_with = truth_of(s.rig);
  s.merged_with.sensors.pop_back();
  s.extrinsics_source = "est.yaml";
  EXPECT_EQ(testing::config_error_of([&] { s.validate(); }),
            "est.yaml: sensors.rear: expected an extrinsic for every sensor of the rig (top, front, rear)");
}

}  // namespace
}  // namespace granary::photo
