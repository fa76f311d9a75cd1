// End to end: the default experiment, simulated, registered and scored, over five seeds.
#include <gtest/gtest.h>

#include "granary/experiment/evaluation_set.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"

namespace granary::experiment {
namespace {

const ResultRow& row_of(const ExperimentOutcome& o, const std::string& sensor, registration::Method m) {
  for (const auto& r : o.rows) {
    if (r.registration.source == sensor && r.registration.method == m) return r;
  }
  throw std::runtime_error("no row for " + sensor);
}

class DefaultExperimentTest : public ::testing::TestWithParam<int> {};

TEST_P(DefaultExperimentTest, GicpRecoversEveryExtrinsicAndBeatsIcp) {
  ExperimentConfig config = parse_experiment(default_experiment_yaml(), "<built-in default>");
  config.seed = static_cast<std::uint64_t>(GetParam());
  // The two methods and the one metric this test judges: the rest of the default run (its other
  // methods, the fixed-point runs, bound, planes and maps) is ReportTest's, on seed 1.
  config.pipeline.methods = {registration::Method::kIcp, registration::Method::kGicp};
  EvaluationSet judged;
  judged.accuracy_bound = judged.planar_consistency = judged.map_quality = judged.fixed_point = false;
  const ExperimentOutcome o = run_experiment(config, judged);

  ASSERT_EQ(o.star.pairs.size(), 2u);
  for (const std::string sensor : {"front", "rear"}) {
    const ResultRow& gicp = row_of(o, sensor, registration::Method::kGicp);
    const ResultRow& icp = row_of(o, sensor, registration::Method::kIcp);
    EXPECT_TRUE(gicp.registration.result.converged) << sensor << ": " << gicp.registration.result.status;
    EXPECT_LT(gicp.error.rotation_deg(), 0.5) << sensor;
    EXPECT_LT(gicp.error.translation_m, 0.05) << sensor;
    // The mechanical measurement was worse: registration did something.
    EXPECT_LT(gicp.error.rotation_deg(), gicp.initial_error.rotation_deg()) << sensor;
    EXPECT_LT(gicp.point_to_plane.symmetric.mean_m, icp.point_to_plane.symmetric.mean_m) << sensor;
    EXPECT_GT(gicp.point_to_plane.symmetric.scored_points, 500u) << sensor;
  }
  EXPECT_EQ(row_of(o, "front", registration::Method::kGicp).pair_kind, "sparse-dense");
  EXPECT_EQ(row_of(o, "rear", registration::Method::kGicp).pair_kind, "sparse-sparse");

  const nlohmann::json report = report_json(o);
  EXPECT_EQ(report["reference"], "top");
  ASSERT_EQ(report["results"].size(), 2 * config.pipeline.methods.size());
  for (const auto& r : report["results"]) {
    for (const char* field :
         {"sensor", "target", "pair_kind", "method", "converged", "rotation_error_deg", "translation_error_m",
          "point_to_plane_error_m", "time_ms", "source_points", "target_points"}) {
      EXPECT_TRUE(r.contains(field)) << field;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, DefaultExperimentTest, ::testing::Values(1, 2, 3, 4, 5));

TEST(DefaultExperimentSeedTest, SameSeedSameNumbers) {
  ExperimentConfig config = default_experiment();
  config.pipeline.methods = {registration::Method::kGicp};
  config.primary_method = registration::Method::kGicp;
  config.seed = 11;
  const ExperimentOutcome a = run_experiment(config);
  const ExperimentOutcome b = run_experiment(config);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_TRUE(a.rows[i].registration.T_target_source.isApprox(b.rows[i].registration.T_target_source, 0.0));
    EXPECT_EQ(a.rows[i].point_to_plane.symmetric.mean_m, b.rows[i].point_to_plane.symmetric.mean_m);
  }
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_EQ(a.pairs[i].bound.information, b.pairs[i].bound.information);
    ASSERT_EQ(a.pairs[i].planes_ransac.size(), b.pairs[i].planes_ransac.size());
    for (std::size_t k = 0; k < a.pairs[i].planes_ransac.size(); ++k) {
      EXPECT_EQ(a.pairs[i].planes_ransac[k].normal_angle_rad, b.pairs[i].planes_ransac[k].normal_angle_rad);
    }
  }
  ASSERT_EQ(a.maps.size(), b.maps.size());
  for (std::size_t i = 0; i < a.maps.size(); ++i) {
    EXPECT_EQ(a.maps[i].quality.mean_map_entropy, b.maps[i].quality.mean_map_entropy);
  }
}

}  // namespace
}  // namespace granary::experiment
