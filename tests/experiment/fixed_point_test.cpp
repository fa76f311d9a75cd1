// The fixed-point test of every run: each method started at the truth of its pair. Started at
// the truth anyway (no initial error), the run's own registrations are the fixed-point test, so
// the drift must be their error (to rounding: the truth correction is composed of the
// extrinsics); and the report carries it for every row.
#include <gtest/gtest.h>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"

namespace granary::experiment {
namespace {

TEST(FixedPointTest, FromTheTruthTheDriftIsTheRunsOwnErrorAndTheReportHoldsIt) {
  ExperimentConfig c = default_experiment();
  c.seed = 5;
  c.initial_error.rotation_sigma_rad = 0.0;
  c.initial_error.translation_sigma_m = 0.0;
  c.pipeline.methods = {registration::Method::kGicpNative, registration::Method::kPointToPlaneNative};
  c.primary_method = registration::Method::kGicpNative;
  EvaluationSet set;
  set.point_to_plane = set.accuracy_bound = set.planar_consistency = set.map_quality = false;
  const ExperimentOutcome o = run_experiment(c, set);
  ASSERT_EQ(o.rows.size(), 4u);
  for (const auto& row : o.rows) {
    ASSERT_TRUE(row.fixed_point.has_value()) << row.registration.source;
    const metrics::PoseError& d = row.fixed_point->drift;
    EXPECT_NEAR(d.translation_m, row.error.translation_m, 1e-9) << row.registration.source;
    EXPECT_NEAR(d.rotation_rad, row.error.rotation_rad, 1e-9) << row.registration.source;
    EXPECT_GT(d.translation_m, 0.0);  // noisy clouds: no method stays exactly at the truth
  }
  const nlohmann::json j = report_json(o);
  for (const auto& r : j["results"]) {
    ASSERT_TRUE(r.contains("fixed_point")) << r.dump();
    EXPECT_NEAR(r["fixed_point"]["drift_translation_m"].get<double>(), r["translation_error_m"].get<double>(), 1e-9);
    EXPECT_EQ(r["fixed_point"]["drift_xyz_m"].size(), 3u);
  }
}

}  // namespace
}  // namespace granary::experiment
