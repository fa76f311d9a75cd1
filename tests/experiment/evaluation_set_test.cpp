// A run asked for fewer metrics: the ones left out are absent from its report (never zero), and
// the ones it computes are the numbers of the full run, bit for bit.
#include <gtest/gtest.h>

#include "granary/experiment/evaluation_set.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"

namespace granary::experiment {
namespace {

EvaluationSet set_of(const std::vector<std::string>& names) {
  std::string problem;
  const auto s = evaluation_set_of(names, problem);
  EXPECT_TRUE(s.has_value()) << problem;
  return s.value_or(EvaluationSet{});
}

TEST(EvaluationSetTest, NamesRoundTripAndPoseIsRequired) {
  EXPECT_TRUE(EvaluationSet{}.full());
  EXPECT_EQ(EvaluationSet{}.names(), evaluation_names());
  EXPECT_EQ(set_of(evaluation_names()).names(), evaluation_names());
  EXPECT_EQ(set_of({"pose"}).names(), std::vector<std::string>{"pose"});
  EXPECT_EQ(set_of({"map_quality", "pose"}).names(), (std::vector<std::string>{"pose", "map_quality"}));
  std::string problem;
  EXPECT_FALSE(evaluation_set_of({"point_to_plane"}, problem));
  EXPECT_EQ(problem, "the list must hold 'pose' (every results row holds the pose errors)");
  EXPECT_FALSE(evaluation_set_of({"pose", "map"}, problem));
  EXPECT_EQ(problem, "unknown metric 'map'");
}

TEST(EvaluationSetTest, APoseOnlyRunLeavesTheOtherMetricsOutAndKeepsItsPoseErrors) {
  ExperimentConfig config = default_experiment();
  config.pipeline.methods = {registration::Method::kGicp};
  const nlohmann::json full = report_json(run_experiment(config));
  const ExperimentOutcome lean_outcome = run_experiment(config, set_of({"pose"}));
  EXPECT_TRUE(lean_outcome.pairs.empty());
  EXPECT_TRUE(lean_outcome.maps.empty());
  const nlohmann::json lean = report_json(lean_outcome);

  for (const char* section : {"accuracy_bound", "planar_consistency", "map_quality"}) {
    EXPECT_TRUE(full.contains(section)) << section;
    EXPECT_FALSE(lean.contains(section)) << section;
  }
  ASSERT_EQ(lean["results"].size(), full["results"].size());
  ASSERT_EQ(lean["results"].size(), 2u);
  for (std::size_t i = 0; i < lean["results"].size(); ++i) {
    const nlohmann::json& a = lean["results"][i];
    const nlohmann::json& b = full["results"][i];
    EXPECT_FALSE(a.contains("point_to_plane_error_m"));
    EXPECT_FALSE(a.contains("bound_ratio"));
    EXPECT_FALSE(a.contains("fixed_point"));
    EXPECT_TRUE(b.contains("point_to_plane_error_m"));
    EXPECT_TRUE(b.contains("fixed_point"));
    for (const char* field : {"rotation_error_deg", "translation_error_m", "T_target_source_est", "converged"}) {
      EXPECT_EQ(a[field], b[field]) << field;
    }
  }
}

TEST(EvaluationSetTest, EachMetricComesBackAloneWhenNamed) {
  ExperimentConfig config = default_experiment();
  config.pipeline.methods = {registration::Method::kGicp};
  const nlohmann::json j = report_json(run_experiment(config, set_of({"pose", "point_to_plane", "map_quality"})));
  EXPECT_TRUE(j["results"][0].contains("point_to_plane_error_m"));
  EXPECT_TRUE(j.contains("map_quality"));
  EXPECT_FALSE(j.contains("accuracy_bound"));
  EXPECT_FALSE(j.contains("planar_consistency"));
}

}  // namespace
}  // namespace granary::experiment
