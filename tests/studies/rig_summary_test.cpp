// The rig in one common frame over a hand-filled study: per sensor the medians and the success
// rate of its errors in the frame, and the whole rig as its worst sensor per trial.
#include "granary/studies/rig_summary.hpp"

#include <gtest/gtest.h>

#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

using testing::ok_trial;
using testing::ScratchDir;

nlohmann::json rig_error(const std::string& sensor, int pairs, double rotation_deg, double translation_m) {
  return {{"method", "gicp"},        {"frame", "top"},
          {"sensor", sensor},        {"pairs", pairs},
          {"success", false},  // the summary judges on its own thresholds, not on this flag
          {"rotation_error_deg", rotation_deg}, {"translation_error_m", translation_m}};
}

const RigCellSummary& row_of(const std::vector<RigCellSummary>& rows, const std::string& sensor) {
  for (const auto& r : rows) {
    if (r.sensor == sensor) return r;
  }
  throw std::runtime_error("no row " + sensor);
}

TEST(RigSummaryTest, EachSensorInTheFrameAndTheWholeRigAsItsWorstSensor) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    store.set_meta("name", "rig");
    store.set_meta("trials_total", "3");
    // Trial 1: both succeed. Trial 2: rear fails on rotation. Trial 3: front fails on translation.
    const double front_rot[] = {0.1, 0.2, 0.3}, front_trans[] = {0.01, 0.02, 0.08};
    const double rear_rot[] = {0.2, 0.9, 0.1}, rear_trans[] = {0.03, 0.01, 0.02};
    for (int i = 0; i < 3; ++i) {
      nlohmann::json report = {{"results", nlohmann::json::array()},
                               {"rig_errors",
                                {rig_error("front", 1, front_rot[i], front_trans[i]),
                                 rig_error("rear", 2, rear_rot[i], rear_trans[i])}}};
      store.add_trial(ok_trial(0, i + 1, "{}"), report);
    }
  }
  const ResultsStore store(scratch.store(), StoreAccess::kReadOnly);
  const std::vector<RigCellSummary> rows = rig_summary(store);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].sensor, kWholeRig);  // the whole rig first

  const RigCellSummary& front = row_of(rows, "front");
  EXPECT_EQ(front.frame, "top");
  EXPECT_EQ(front.method, "gicp");
  EXPECT_EQ(front.trials, 3u);
  EXPECT_EQ(front.pairs_min, 1);
  EXPECT_NEAR(front.rotation_median_deg, 0.2, 1e-12);
  EXPECT_NEAR(front.translation_median_m, 0.02, 1e-12);
  EXPECT_EQ(front.success.hits, 2u);

  const RigCellSummary& rear = row_of(rows, "rear");
  EXPECT_EQ(rear.pairs_max, 2);
  EXPECT_EQ(rear.success.hits, 2u);

  // Worst per trial: rotation 0.2, 0.9, 0.3; translation 0.03, 0.02, 0.08; all succeed in trial 1 only.
  const RigCellSummary& all = row_of(rows, kWholeRig);
  EXPECT_EQ(all.trials, 3u);
  EXPECT_NEAR(all.rotation_median_deg, 0.3, 1e-12);
  EXPECT_NEAR(all.translation_median_m, 0.03, 1e-12);
  EXPECT_EQ(all.success.hits, 1u);
  EXPECT_EQ(all.pairs_min, 1);
  EXPECT_EQ(all.pairs_max, 2);

  // Looser thresholds count more successes: the summary's criterion, not the stored flag.
  const std::vector<RigCellSummary> loose = rig_summary(store, {1.0, 0.1});
  EXPECT_EQ(row_of(loose, kWholeRig).success.hits, 3u);

  const std::string md = rig_summary_markdown("rig", rows);
  EXPECT_NE(md.find("| 0 | {} | top | all | gicp | 1-2 | 3 | 0.300 |"), std::string::npos) << md;
  EXPECT_NE(rig_summary_csv(rows).find("0,\"{}\",top,front,gicp,1,1,3,0.200000,"), std::string::npos)
      << rig_summary_csv(rows);
}

TEST(RigSummaryTest, ReportsWithoutRigErrorsGiveNoRows) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    store.set_meta("trials_total", "1");
    store.add_trial(ok_trial(0, 1, "{}"), testing::report_of({{"front", "gicp", true, 0.1, 0.01, 0.04, 10.0}}));
  }
  EXPECT_TRUE(rig_summary(ResultsStore(scratch.store(), StoreAccess::kReadOnly)).empty());
}

}  // namespace
}  // namespace granary::studies
