// The fixed-point test of every run: each method started at the truth of its pair. Started at
// the truth anyway (no initial error), the run's own registrations are the fixed-point test, so
// the drift must be their error to the last bit; and the report carries it for every row.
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
    EXPECT_DOUBLE_EQ(d.translation_m, row.error.translation_m) << row.registration.source;
    EXPECT_DOUBLE_EQ(d.rotation_rad, row.error.rotation_rad) << row.registration.source;
    EXPECT_GT(d.translation_m, 0.0);  // noisy clouds: no method stays exactly at the truth
  }
  const nlohmann::json j = report_json(o);
  for (const auto& r : j["results"]) {
    ASSERT_TRUE(r.contains("fixed_point")) << r.dump();
    EXPECT_EQ(r["fixed_point"]["drift_translation_m"], r["translation_error_m"]);
    EXPECT_EQ(r["fixed_point"]["drift_xyz_m"].size(), 3u);
  }
}

}  // namespace
}  // namespace granary::experiment
