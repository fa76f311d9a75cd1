// The rig's errors in one common frame, on a hand-built three-sensor outcome whose estimates
// carry known errors: chains of registrations compose, and the reference's initial extrinsic
// cancels, so rigs registered around different references can be compared.
#include "granary/experiment/rig_errors.hpp"

#include <gtest/gtest.h>

#include "granary/core/pose.hpp"
#include "granary/core/units.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

const RigError& find(const std::vector<RigError>& errors, const std::string& frame, const std::string& sensor) {
  for (const auto& e : errors) {
    if (e.frame == frame && e.sensor == sensor) return e;
  }
  throw std::runtime_error("no rig error " + frame + " -> " + sensor);
}

Eigen::Isometry3d pose(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg) {
  return core::make_pose({x, y, z}, Eigen::Vector3d(roll_deg, pitch_deg, yaw_deg) * (core::kPi / 180.0));
}

// Sensors a (the reference), b and c; the tree is b -> a, c -> b. b's registration is 1 cm off
// along its x, c's 0.7 deg off about its z.
ExperimentOutcome chain_outcome(const Eigen::Isometry3d& T_base_a_init) {
  ExperimentOutcome o;
  o.config.pipeline.methods = {Method::kGicp};
  const std::vector<std::pair<std::string, Eigen::Isometry3d>> truth = {
      {"a", pose(0.0, 0.0, 1.9, 0, 0, 0)}, {"b", pose(0.7, 0.0, 1.0, 0, 5, 0)}, {"c", pose(0.6, 0.4, 1.1, 0, 5, 30)}};
  for (const auto& [name, T] : truth) {
    SimulatedSensor s;
    s.mount.name = name;
    s.mount.T_base_sensor = T;
    s.T_base_sensor_init = T;
    o.sensors.push_back(s);
  }
  o.sensors[0].T_base_sensor_init = T_base_a_init;
  o.star.reference.sensor = "a";
  o.star.edges = {{"b", "a", 0.5}, {"c", "b", 0.4}};
  const Eigen::Isometry3d E_b = pose(0.01, 0.0, 0.0, 0, 0, 0);
  const Eigen::Isometry3d E_c = pose(0.0, 0.0, 0.0, 0, 0, 0.7);
  const Eigen::Isometry3d T_a_b = truth[0].second.inverse() * truth[1].second;
  const Eigen::Isometry3d T_b_c = truth[1].second.inverse() * truth[2].second;
  ResultRow b;
  b.registration.source = "b";
  b.registration.method = Method::kGicp;
  b.registration.T_base_source = T_base_a_init * T_a_b * E_b;
  ResultRow c;
  c.registration.source = "c";
  c.registration.method = Method::kGicp;
  c.registration.T_base_source = b.registration.T_base_source * T_b_c * E_c;
  o.rows = {b, c};
  return o;
}

TEST(RigErrorsTest, EveryOrderedPairOfSensorsWithTheRegistrationsBetweenThem) {
  const std::vector<RigError> errors = rig_errors(chain_outcome(pose(0, 0, 1.9, 0, 0, 0)));
  ASSERT_EQ(errors.size(), 6u);  // 3 frames x 2 other sensors, one method
  EXPECT_EQ(find(errors, "a", "b").pairs, 1);
  EXPECT_EQ(find(errors, "b", "c").pairs, 1);
  EXPECT_EQ(find(errors, "a", "c").pairs, 2);
  EXPECT_EQ(find(errors, "c", "a").pairs, 2);
  for (const auto& e : errors) EXPECT_EQ(e.method, "gicp");
}

TEST(RigErrorsTest, ErrorsAreThoseOfTheRelativePoseAndJudgedOnTheSuccessThresholds) {
  const std::vector<RigError> errors = rig_errors(chain_outcome(pose(0, 0, 1.9, 0, 0, 0)));
  const RigError& ab = find(errors, "a", "b");
  EXPECT_NEAR(ab.error.translation_m, 0.01, 1e-12);
  EXPECT_NEAR(ab.error.rotation_deg(), 0.0, 1e-9);
  EXPECT_TRUE(ab.success);
  const RigError& bc = find(errors, "b", "c");
  EXPECT_NEAR(bc.error.rotation_deg(), 0.7, 1e-9);
  EXPECT_NEAR(bc.error.translation_m, 0.0, 1e-12);
  EXPECT_FALSE(bc.success);  // 0.7 deg > 0.5 deg
  // a -> c composes both: the rotation is c's alone, the translation b's 1 cm turned into c's frame.
  const RigError& ac = find(errors, "a", "c");
  EXPECT_NEAR(ac.error.rotation_deg(), 0.7, 1e-9);
  EXPECT_NEAR(ac.error.translation_m, 0.01, 1e-12);
  EXPECT_FALSE(ac.success);
  // The reverse pair has the same rotation error.
  EXPECT_NEAR(find(errors, "c", "a").error.rotation_deg(), 0.7, 1e-9);
}

TEST(RigErrorsTest, TheReferencesInitialExtrinsicCancels) {
  const std::vector<RigError> at_truth = rig_errors(chain_outcome(pose(0, 0, 1.9, 0, 0, 0)));
  const std::vector<RigError> off = rig_errors(chain_outcome(pose(0.05, -0.03, 1.95, 2.0, -1.0, 3.0)));
  ASSERT_EQ(at_truth.size(), off.size());
  for (std::size_t i = 0; i < off.size(); ++i) {
    EXPECT_EQ(off[i].frame, at_truth[i].frame);
    EXPECT_EQ(off[i].sensor, at_truth[i].sensor);
    EXPECT_NEAR(off[i].error.rotation_rad, at_truth[i].error.rotation_rad, 1e-9) << off[i].frame << off[i].sensor;
    EXPECT_NEAR(off[i].error.translation_m, at_truth[i].error.translation_m, 1e-9) << off[i].frame << off[i].sensor;
  }
}

}  // namespace
}  // namespace granary::experiment
