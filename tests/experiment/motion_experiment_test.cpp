// End to end with the robot moving during the sweeps: the motion distortion spoils the
// calibration, and deskewing each scan with the known motion restores it.
#include <gtest/gtest.h>

#include "granary/core/units.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

ExperimentOutcome run_moving(bool deskew) {
  ExperimentConfig c =
      parse_experiment(std::string("robot:\n  velocity_mps: [1.0, 0.0, 0.0]\n  yaw_rate_deg_s: 20.0\n  deskew: ") +
                           (deskew ? "true" : "false") + "\npipeline: {methods: [gicp]}\n",
                       "moving.yaml");
  return run_experiment(c);
}

const ResultRow& row_of(const ExperimentOutcome& o, const std::string& sensor) {
  for (const auto& r : o.rows) {
    if (r.registration.source == sensor) return r;
  }
  throw std::runtime_error("no row for " + sensor);
}

TEST(MotionExperimentTest, DeskewRestoresTheCalibrationOfAMovingRobot) {
  const ExperimentOutcome raw = run_moving(false);
  const ExperimentOutcome fixed = run_moving(true);
  EXPECT_NEAR(raw.config.motion.yaw_rate_radps, 20.0 * core::kPi / 180.0, 1e-9);
  // 1 m/s and 20 deg/s over a 0.1-0.5 s sweep: the dense front scan is smeared by decimetres.
  const ResultRow& front_raw = row_of(raw, "front");
  EXPECT_TRUE(front_raw.error.rotation_deg() > 0.5 || front_raw.error.translation_m > 0.05)
      << front_raw.error.rotation_deg() << " deg, " << front_raw.error.translation_m << " m";
  for (const std::string sensor : {"front", "rear"}) {
    const ResultRow& r = row_of(fixed, sensor);
    EXPECT_TRUE(r.registration.result.converged) << sensor;
    EXPECT_LT(r.error.rotation_deg(), 0.5) << sensor;
    EXPECT_LT(r.error.translation_m, 0.05) << sensor;
  }
  EXPECT_LT(row_of(fixed, "front").error.rotation_deg(), front_raw.error.rotation_deg());
}

}  // namespace
}  // namespace granary::experiment
