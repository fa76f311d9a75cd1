// A run tells its caller how far it is: every stage in turn, each from 0 to its number of items,
// the numbers of the run's own rig, pairs and methods.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

struct Report {
  std::string stage;
  std::size_t done;
  std::size_t total;
};

TEST(RunProgressTest, EveryStageRunsFromNothingToItsTotalInTheOrderOfTheRun) {
  ExperimentConfig config = default_experiment();
  config.pipeline.methods = {registration::Method::kGicpNative, registration::Method::kPointToPlaneNative};
  config.primary_method = registration::Method::kGicpNative;
  std::vector<Report> reports;
  const ExperimentOutcome o =
      run_experiment(config, {}, [&](const std::string& stage, std::size_t done, std::size_t total) {
        reports.push_back({stage, done, total});
      });
  const std::size_t sensors = config.rig.sensors.size(), pairs = o.star.pairs.size(), methods = 2;
  ASSERT_EQ(pairs, sensors - 1);
  const std::vector<std::pair<std::string, std::size_t>> expected = {{"sensors simulated", sensors},
                                                                     {"registrations", pairs * methods},
                                                                     {"fixed-point runs", pairs * methods},
                                                                     {"pairs scored", pairs},
                                                                     {"maps scored", methods + 2}};
  std::size_t k = 0;
  for (const auto& [stage, total] : expected) {
    for (std::size_t done = 0; done <= total; ++done, ++k) {
      ASSERT_LT(k, reports.size()) << stage;
      EXPECT_EQ(reports[k].stage, stage);
      EXPECT_EQ(reports[k].total, total) << stage;
      EXPECT_EQ(reports[k].done, done) << stage;
    }
  }
  EXPECT_EQ(k, reports.size()) << "a report after the last stage: " << reports.back().stage;
}

}  // namespace
}  // namespace granary::experiment
