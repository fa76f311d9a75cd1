#include "granary/studies/sweep_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "../config_error_of.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

using testing::ok_trial;
using testing::report_of;
using testing::ScratchDir;

using testing::kNaN;
const std::string kFine = R"({"pipeline.voxel_leaf_m":0.1})";
const std::string kCoarse = R"({"pipeline.voxel_leaf_m":0.2})";

// Eight stored trials: cell 0 has five seeds of front/gicp with hand-picked errors, cell 1 two
// seeds of front/gicp (one rotation not finite) and a third that ended with an error.
void fill(ResultsStore& store) {
  store.set_meta("name", "hand");
  store.set_meta("trials_total", "8");
  store.set_meta("swept_fields", R"(["pipeline.voxel_leaf_m"])");
  const double rotation_deg[] = {0.4, 0.1, 2.0, 0.3, 0.2};  // unsorted on purpose
  const double translation_m[] = {0.04, 0.01, 0.10, 0.03, 0.02};
  const double time_ms[] = {40.0, 10.0, 50.0, 30.0, 20.0};
  for (int i = 0; i < 5; ++i) {
    const bool converged = i != 3;  // seed 4 not flagged converged: success is judged on truth alone
    store.add_trial(
        ok_trial(0, i + 1, kFine),
        report_of({{"front", "gicp", converged, rotation_deg[i], translation_m[i], 0.001 * (i + 1), time_ms[i]}}));
  }
  store.add_trial(ok_trial(1, 1, kCoarse), report_of({{"front", "gicp", true, 1.0, 0.01, 0.002, 12.0}}));
  store.add_trial(ok_trial(1, 2, kCoarse), report_of({{"front", "gicp", false, kNaN, 0.5, 0.004, 14.0}}));
  store.add_trial(testing::failed_trial(1, 3, kCoarse, "too few points"), nullptr);
}

TEST(QuantileTest, InterpolatesLinearlyBetweenSortedValues) {
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.9), 9.1);  // position 0.9 * 9 = 8.1
  EXPECT_DOUBLE_EQ(quantile({5.0}, 0.9), 5.0);
}

TEST(QuantileTest, IgnoresWhatIsNotFiniteAndIsNaNForNothing) {
  EXPECT_DOUBLE_EQ(quantile({kNaN, 3.0, std::numeric_limits<double>::infinity(), 1.0}, 0.5), 2.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  EXPECT_TRUE(std::isnan(quantile({kNaN}, 0.5)));
}

TEST(SweepSummaryTest, QuantilesMeansAndSuccessOfAHandFilledStore) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    fill(store);
  }
  const SweepSummary s = summarize_sweep(scratch.dir());
  EXPECT_EQ(s.name, "hand");
  EXPECT_EQ(s.trials_total, 8u);
  EXPECT_EQ(s.trials_finished, 8u);
  EXPECT_EQ(s.trials_failed, 1u);
  EXPECT_FALSE(s.partial());
  EXPECT_EQ(s.swept_fields, std::vector<std::string>{"pipeline.voxel_leaf_m"});
  ASSERT_EQ(s.rows.size(), 2u);

  const CellSummary& fine = s.rows[0];
  EXPECT_EQ(fine.cell, 0);
  EXPECT_EQ(fine.params, kFine);
  EXPECT_EQ(fine.sensor, "front");
  EXPECT_EQ(fine.method, "gicp");
  EXPECT_EQ(fine.trials, 5u);
  EXPECT_DOUBLE_EQ(fine.rotation_median_deg, 0.3);
  EXPECT_NEAR(fine.rotation_p90_deg, 1.36, 1e-12);  // 0.4 + 0.6 * (2.0 - 0.4)
  EXPECT_DOUBLE_EQ(fine.rotation_max_deg, 2.0);
  EXPECT_DOUBLE_EQ(fine.translation_median_m, 0.03);
  EXPECT_NEAR(fine.translation_p90_m, 0.076, 1e-12);  // 0.04 + 0.6 * (0.10 - 0.04)
  EXPECT_DOUBLE_EQ(fine.translation_max_m, 0.10);
  EXPECT_NEAR(fine.point_to_plane_median_m, 0.003, 1e-12);
  EXPECT_DOUBLE_EQ(fine.time_median_ms, 30.0);
  // Seeds 1, 2, 4 and 5 succeed (seed 4 although not flagged converged); seed 3 is 2 deg off.
  EXPECT_DOUBLE_EQ(fine.success_rate, 0.8);
  EXPECT_EQ(fine.success.hits, 4u);
  EXPECT_EQ(fine.success.trials, 5u);
  EXPECT_NEAR(fine.success.low(), 0.37553, 1e-5);  // Wilson, z = 1.96
  EXPECT_NEAR(fine.success.high(), 0.96378, 1e-5);

  const CellSummary& coarse = s.rows[1];
  EXPECT_EQ(coarse.cell, 1);
  EXPECT_EQ(coarse.params, kCoarse);
  EXPECT_EQ(coarse.trials, 2u);                       // the failed trial has no registration to count
  EXPECT_DOUBLE_EQ(coarse.rotation_median_deg, 1.0);  // the NaN left out
  EXPECT_NEAR(coarse.translation_median_m, 0.255, 1e-12);
  EXPECT_NEAR(coarse.translation_p90_m, 0.451, 1e-12);  // 0.01 + 0.9 * (0.5 - 0.01)
  EXPECT_DOUBLE_EQ(coarse.time_median_ms, 13.0);
  EXPECT_DOUBLE_EQ(coarse.success_rate, 0.0);  // 1.0 deg is above 0.5 deg
  EXPECT_DOUBLE_EQ(coarse.success.low(), 0.0);
  EXPECT_NEAR(coarse.success.high(), 0.65762, 1e-5);
}

TEST(SweepSummaryTest, TheConvergedFlagIsScoredAgainstSuccess) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    fill(store);
  }
  const SweepSummary s = summarize_sweep(scratch.dir());
  ASSERT_EQ(s.flags.size(), 1u);
  // Flagged: cell 0 seeds 1, 2, 3, 5 and cell 1 seed 1; successes: cell 0 seeds 1, 2, 4, 5.
  EXPECT_EQ(s.flags[0].method, "gicp");
  EXPECT_EQ(s.flags[0].precision.hits, 3u);
  EXPECT_EQ(s.flags[0].precision.trials, 5u);
  EXPECT_EQ(s.flags[0].recall.hits, 3u);
  EXPECT_EQ(s.flags[0].recall.trials, 4u);
  EXPECT_NE(summary_table(s).find("gicp: precision 60% [23-88%] (3/5), recall 75% [30-95%] (3/4)"), std::string::npos)
      << summary_table(s);
}

TEST(SweepSummaryTest, TheConvergedFlagIsAlsoScoredOverAllMethods) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    store.set_meta("name", "two methods");
    store.set_meta("trials_total", "3");
    store.set_meta("swept_fields", "[]");
    // gicp: flagged twice, both successes, no other success; ndt: flagged twice, one a 2 deg
    // failure, and one unflagged success.
    store.add_trial(ok_trial(0, 1, "{}"), report_of({{"front", "gicp", true, 0.1, 0.01, 0.001, 10.0},
                                                     {"front", "ndt", true, 2.0, 0.10, 0.001, 10.0}}));
    store.add_trial(ok_trial(0, 2, "{}"), report_of({{"front", "gicp", true, 0.2, 0.01, 0.001, 10.0},
                                                     {"front", "ndt", false, 0.2, 0.02, 0.001, 10.0}}));
    store.add_trial(ok_trial(0, 3, "{}"), report_of({{"front", "gicp", false, 3.0, 0.30, 0.001, 10.0},
                                                     {"front", "ndt", true, 0.1, 0.01, 0.001, 10.0}}));
  }
  const SweepSummary s = summarize_sweep(scratch.dir());
  ASSERT_EQ(s.flags.size(), 2u);
  EXPECT_EQ(s.flags_pooled.method, "all methods");
  EXPECT_EQ(s.flags_pooled.precision.hits, 3u);
  EXPECT_EQ(s.flags_pooled.precision.trials, 4u);
  EXPECT_EQ(s.flags_pooled.recall.hits, 3u);
  EXPECT_EQ(s.flags_pooled.recall.trials, 4u);
  const std::string table = summary_table(s);
  EXPECT_NE(table.find("gicp: precision 100% [34-100%] (2/2), recall 100% [34-100%] (2/2)"), std::string::npos) << table;
  EXPECT_NE(table.find("ndt: precision 50% [9-91%] (1/2), recall 50% [9-91%] (1/2)"), std::string::npos) << table;
  EXPECT_NE(table.find("all methods: precision 75% [30-95%] (3/4), recall 75% [30-95%] (3/4)"), std::string::npos)
      << table;
}

TEST(SweepSummaryTest, TheSuccessCriterionIsTheCallers) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    fill(store);
  }
  const SweepSummary s = summarize_sweep(scratch.dir(), SuccessCriterion{5.0, 0.2});
  EXPECT_DOUBLE_EQ(s.rows[0].success_rate, 1.0);  // seed 3's 2 deg and 10 cm now pass
  EXPECT_DOUBLE_EQ(s.rows[1].success_rate, 0.5);
}

TEST(SweepSummaryTest, AStoreMissingTrialsIsPartial) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    fill(store);
    store.set_meta("trials_total", "10");
  }
  const SweepSummary s = summarize_sweep(scratch.dir());
  EXPECT_TRUE(s.partial());
  EXPECT_NE(summary_table(s).find("8 of 10 trials finished (partial"), std::string::npos);
}

TEST(SweepSummaryTest, NoStoreOrNoTrialIsAnErrorThatSaysSo) {
  ScratchDir scratch;
  const std::string db = scratch.store();
  EXPECT_EQ(testing::config_error_of([&] { summarize_sweep(scratch.dir()); }).rfind(db + ": no results store here", 0),
            0u);
  {
    ResultsStore store(db, StoreAccess::kReadWrite);
    store.set_meta("trials_total", "4");
  }
  EXPECT_EQ(testing::config_error_of([&] { summarize_sweep(scratch.dir()); }),
            db + ": holds no finished trial yet (0 of 4)");
}

TEST(SweepSummaryTest, CsvShowsTheNumbers) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    fill(store);
  }
  std::istringstream csv(summary_csv(summarize_sweep(scratch.dir())));
  std::string header, fine, coarse, extra;
  std::getline(csv, header);
  std::getline(csv, fine);
  std::getline(csv, coarse);
  EXPECT_FALSE(std::getline(csv, extra));
  EXPECT_EQ(header,
            "cell,pipeline.voxel_leaf_m,sensor,method,trials,rotation_median_deg,rotation_p90_deg,rotation_max_deg,"
            "translation_median_m,translation_p90_m,translation_max_m,point_to_plane_median_m,one_way_median_m,"
            "one_way_truth_median_m,one_way_excess_median_m,point_to_plane_truth_median_m,"
            "point_to_plane_excess_median_m,success_rate,success_low,success_high,time_median_ms");
  EXPECT_EQ(
      fine,
      "0,0.1,front,gicp,5,0.300000,1.360000,2.000000,0.030000,0.076000,0.100000,0.003000,n/a,n/a,n/a,n/a,n/a,0.8000,"
      "0.3755,0.9638,30.000");
  EXPECT_EQ(
      coarse,
      "1,0.2,front,gicp,2,1.000000,1.000000,1.000000,0.255000,0.451000,0.500000,0.003000,n/a,n/a,n/a,n/a,n/a,0.0000,"
      "0.0000,0.6576,13.000");
}

TEST(SweepSummaryTest, TableAndMarkdownShowTheNumbers) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    fill(store);
  }
  const SweepSummary s = summarize_sweep(scratch.dir());
  const std::string table = summary_table(s);
  EXPECT_EQ(table.rfind("granary: sweep 'hand': 8 of 8 trials finished, 1 ended with an error\n", 0), 0u) << table;
  std::istringstream lines(table);
  std::string line, row;
  while (std::getline(lines, line)) {
    if (line.rfind("0 ", 0) == 0) row = line;
  }
  std::istringstream words(row);
  std::vector<std::string> cells;
  for (std::string w; words >> w;) cells.push_back(w);
  EXPECT_EQ(cells, (std::vector<std::string>{"0", "pipeline.voxel_leaf_m=0.1", "front", "gicp", "5", "0.300", "1.360",
                                             "2.000", "0.0300", "0.0760", "n/a", "n/a", "n/a", "80%", "[38-96%]",
                                             "30.0"}))
      << table;

  const std::string md = summary_markdown(s, {"plot_a.png"});
  EXPECT_NE(md.find("![plot_a.png](plot_a.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0 | pipeline.voxel_leaf_m=0.1 | front | gicp | 5 | 0.300 | 1.360 | 0.0300 | 0.0760 | n/a | "
                    "n/a | n/a | 80% [38-96%] | 30.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find(
          "| 1 | pipeline.voxel_leaf_m=0.2 | front | gicp | 2 | 1.000 | 1.000 | 0.2550 | 0.4510 | n/a | n/a | n/a | 0% "
          "[0-66%] | 13.0 |"),
      std::string::npos)
      << md;
}

// Three trials with the point-to-plane error and its floor, a fourth without (evaluation: pose).
// The excess is a median over the trials, not the difference of the two medians.
TEST(SweepSummaryTest, ShowsTheOneWayErrorItsTruthFloorAndTheExcess) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    store.set_meta("name", "floor");
    store.set_meta("trials_total", "4");
    const double one_way[] = {0.060, 0.050, 0.070};
    const double one_way_truth[] = {0.054, 0.049, 0.053};  // excess 0.006, 0.001, 0.017
    const double symmetric[] = {0.045, 0.041, 0.050};
    const double truth[] = {0.040, 0.040, 0.041};  // excess 0.005, 0.001, 0.009
    for (int i = 0; i < 3; ++i) {
      store.add_trial(ok_trial(0, i + 1, "{}"), report_of({{"front", "gicp", true, 0.1, 0.01, symmetric[i], 10.0,
                                                            one_way[i], one_way_truth[i], truth[i]}}));
    }
    store.add_trial(ok_trial(0, 4, "{}"), report_of({{"front", "gicp", true, 0.1, 0.01, kNaN, 10.0}}));
  }
  const SweepSummary s = summarize_sweep(scratch.dir());
  ASSERT_EQ(s.rows.size(), 1u);
  const CellSummary& c = s.rows[0];
  EXPECT_EQ(c.trials, 4u);
  EXPECT_NEAR(c.one_way_median_m, 0.060, 1e-12);
  EXPECT_NEAR(c.one_way_truth_median_m, 0.053, 1e-12);
  EXPECT_NEAR(c.one_way_excess_median_m, 0.006, 1e-12);  // the medians' difference would be 0.007
  EXPECT_NEAR(c.point_to_plane_median_m, 0.045, 1e-12);
  EXPECT_NEAR(c.point_to_plane_truth_median_m, 0.040, 1e-12);
  EXPECT_NEAR(c.point_to_plane_excess_median_m, 0.005, 1e-12);

  std::istringstream lines(summary_table(s));
  std::string line, row;
  while (std::getline(lines, line)) {
    if (line.rfind("0 ", 0) == 0) row = line;
  }
  std::istringstream words(row);
  std::vector<std::string> cells;
  for (std::string w; words >> w;) cells.push_back(w);
  ASSERT_EQ(cells.size(), 16u) << row;
  EXPECT_EQ(std::vector<std::string>(cells.begin() + 10, cells.begin() + 13),
            (std::vector<std::string>{"0.0600", "0.0530", "0.0060"}))
      << row;
  EXPECT_NE(summary_markdown(s, {}).find("| 0.0100 | 0.0100 | 0.0600 | 0.0530 | 0.0060 | 100% "), std::string::npos)
      << summary_markdown(s, {});
  EXPECT_NE(summary_csv(s).find(",0.045000,0.060000,0.053000,0.006000,0.040000,0.005000,1.0000,"), std::string::npos)
      << summary_csv(s);
}

TEST(SweepSummaryTest, NothingNumericSweptIsNothingToPlot) {
  ScratchDir scratch;
  SweepSummary s;
  s.name = "models";
  s.swept_fields = {"sensors.0.model"};
  CellSummary row;
  row.params = R"({"sensors.0.model":"[vlp16]"})";
  row.sensor = "front";
  row.method = "gicp";
  s.rows = {row};
  EXPECT_TRUE(plot_summary(s, scratch.dir()).empty());
  EXPECT_TRUE(std::filesystem::is_empty(scratch.dir()));
}

}  // namespace
}  // namespace granary::studies
