#include "granary/studies/regression_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../config_error_of.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

using testing::ok_trial;
using testing::report_of;
using testing::ScratchDir;

// A sweep of two cells of front/gicp: cell 0's rotation errors 0.1, 0.2, 0.3 deg (median 0.2,
// all successes), cell 1's 1.0, 2.0, 3.0 deg (median 2.0, no success).
void fill_sweep(const ScratchDir& scratch) {
  ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
  store.set_meta("name", "gate");
  store.set_meta("trials_total", "6");
  for (int cell = 0; cell < 2; ++cell) {
    for (int seed = 1; seed <= 3; ++seed) {
      const double rotation_deg = (cell == 0 ? 0.1 : 1.0) * seed;
      store.add_trial(ok_trial(cell, seed, "{}"), report_of({{"front", "gicp", true, rotation_deg, 0.01}}));
    }
  }
}

BaselineCheck check(const std::string& metric, double value, double tolerance, int cell = -1,
                    bool higher_is_better = false) {
  return BaselineCheck{"front", "gicp", cell, metric, value, tolerance, higher_is_better};
}

std::vector<std::string> messages(const std::vector<Regression>& regressions) {
  std::vector<std::string> out;
  for (const auto& r : regressions) out.push_back(r.message);
  return out;
}

TEST(RegressionCheckTest, ASweepWithinItsBaselinePasses) {
  ScratchDir scratch;
  fill_sweep(scratch);
  EXPECT_TRUE(check_against_baseline(scratch.dir(), {check("rotation_median_deg", 0.2, 0.0, 0),
                                                     check("rotation_median_deg", 1.5, 0.5),  // 2.0 = 1.5 + 0.5
                                                     check("success_rate", 1.0, 0.0, 0, true)})
                  .empty());
}

TEST(RegressionCheckTest, NamesTheMetricAndCellThatRegress) {
  ScratchDir scratch;
  fill_sweep(scratch);
  const std::vector<Regression> r =
      check_against_baseline(scratch.dir(), {check("rotation_median_deg", 0.25, 0.05),  // every cell: cell 1 regresses
                                             check("success_rate", 0.5, 0.1, -1, true)});
  EXPECT_EQ(messages(r),
            (std::vector<std::string>{"front gicp cell 1 rotation_median_deg: 2 > baseline 0.25 + tolerance 0.05",
                                      "front gicp cell 1 success_rate: 0 < baseline 0.5 - tolerance 0.1"}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].what, "front gicp cell 1 rotation_median_deg");
  EXPECT_DOUBLE_EQ(r[0].value, 2.0);
  EXPECT_DOUBLE_EQ(r[0].baseline, 0.25);
  EXPECT_DOUBLE_EQ(r[0].tolerance, 0.05);
}

TEST(RegressionCheckTest, AMetricMissingFromTheSweepIsARegression) {
  ScratchDir scratch;
  fill_sweep(scratch);
  BaselineCheck rear = check("rotation_median_deg", 1.0, 1.0);
  rear.sensor = "rear";
  const std::vector<Regression> r = check_against_baseline(scratch.dir(), {rear});
  EXPECT_EQ(messages(r), std::vector<std::string>{"rear gicp rotation_median_deg: missing from the sweep"});
  EXPECT_EQ(
      testing::config_error_of([&] { check_against_baseline(scratch.dir(), {check("rotation_error", 1.0, 0.0)}); }),
      scratch.dir() + ": rotation_error: expected a summary metric (rotation_median_deg, success_rate, ...)");
}

TEST(RegressionCheckTest, AReportIsCheckedRowByRow) {
  ScratchDir scratch;
  nlohmann::json report = report_of({{"front", "gicp", false, 0.3, 0.02}});
  std::ofstream(scratch.file("report.json")) << report.dump();
  const std::vector<BaselineCheck> checks = {check("rotation_error_deg", 0.25, 0.1),
                                             check("converged", 1.0, 0.0, -1, true),
                                             check("inlier_ratio", 0.5, 0.1, -1, true)};
  const std::vector<std::string> expected = {"front gicp converged: 0 < baseline 1 - tolerance 0",
                                             "front gicp inlier_ratio: missing from the report"};
  EXPECT_EQ(messages(check_against_baseline(scratch.file("report.json"), checks)), expected);
  EXPECT_EQ(messages(check_against_baseline(scratch.dir(), checks)), expected);  // a run directory

  std::ofstream(scratch.file("other.json")) << R"({"sensors": []})";
  EXPECT_EQ(testing::config_error_of([&] { check_against_baseline(scratch.file("other.json"), checks); }),
            scratch.file("other.json") + ": results: expected a granary report with results");
}

// A photo report has no result rows: its checks name fields by path.
TEST(RegressionCheckTest, APhotoReportIsCheckedFieldByField) {
  ScratchDir scratch;
  std::ofstream(scratch.file("report.json")) << R"({"kind": "photo", "complete": true,
      "fine": {"total_xyz_px": {"rmse": 0.9}, "converged": false, "reason": "text"},
      "gross_errors": {"recall": 0.8}})";
  const auto field = [](const std::string& path, double value, double tolerance, bool higher_is_better = false) {
    return BaselineCheck{"", "", -1, path, value, tolerance, higher_is_better};
  };
  EXPECT_TRUE(check_against_baseline(scratch.dir(), {field("fine.total_xyz_px.rmse", 0.8, 0.1)}).empty());
  EXPECT_EQ(messages(check_against_baseline(scratch.dir(), {field("fine.total_xyz_px.rmse", 0.8, 0.05),
                                                            field("gross_errors.recall", 0.9, 0.05, true),
                                                            field("fine.converged", 1.0, 0.0, true),
                                                            field("fine.reason", 1.0, 0.0),
                                                            field("fine.total_xyz_px.max", 1.0, 0.0),
                                                            field("fine.total_xyz_px.rmse.x", 1.0, 0.0)})),
            (std::vector<std::string>{
                "fine.total_xyz_px.rmse: 0.9 > baseline 0.8 + tolerance 0.05",
                "gross_errors.recall: 0.8 < baseline 0.9 - tolerance 0.05",
                "fine.converged: 0 < baseline 1 - tolerance 0",
                "fine.reason: missing from the report, or not a number",
                "fine.total_xyz_px.max: missing from the report, or not a number",
                "fine.total_xyz_px.rmse.x: missing from the report, or not a number"}));
  // A LiDAR run's check on a photo report, and a photo check on a LiDAR report, are errors.
  EXPECT_EQ(testing::config_error_of([&] { check_against_baseline(scratch.dir(), {check("converged", 1.0, 0.0)}); }),
            scratch.file("report.json") +
                ": front gicp: a photo report has no sensors or methods: name its field by path alone");
  std::ofstream(scratch.file("lidar.json")) << report_of({{"front", "gicp", true, 0.3, 0.02}}).dump();
  EXPECT_EQ(testing::config_error_of(
                [&] { check_against_baseline(scratch.file("lidar.json"), {field("fine.image_rmse_px", 1.0, 0.0)}); }),
            scratch.file("lidar.json") +
                ": fine.image_rmse_px: a check without sensor and method is for a photo report; this is a LiDAR "
                "run's");
}

TEST(RegressionCheckTest, ASweepCheckNamesASensorAndAMethod) {
  ScratchDir scratch;
  fill_sweep(scratch);
  EXPECT_EQ(testing::config_error_of([&] {
              check_against_baseline(scratch.dir(), {BaselineCheck{"", "", -1, "success_rate", 1.0, 0.0, true}});
            }),
            scratch.dir() + ": success_rate: a sweep's checks name a sensor and a method");
}

TEST(RegressionCheckTest, LoadsABaseline) {
  ScratchDir scratch;
  std::ofstream(scratch.file("baseline.json")) << R"({"checks": [
             {"sensor": "rear", "method": "gicp", "metric": "rotation_error_deg", "value": 0.095, "tolerance": 0.25},
             {"sensor": "front", "method": "ndt", "metric": "success_rate", "value": 0.8, "tolerance": 0.1,
              "cell": 2, "higher_is_better": true},
             {"metric": "fine.image_rmse_px", "value": 0.45, "tolerance": 0.05}]})";
  const std::vector<BaselineCheck> checks = load_baseline(scratch.file("baseline.json"));
  ASSERT_EQ(checks.size(), 3u);
  EXPECT_EQ(checks[0].sensor, "rear");
  EXPECT_EQ(checks[0].method, "gicp");
  EXPECT_EQ(checks[0].metric, "rotation_error_deg");
  EXPECT_DOUBLE_EQ(checks[0].value, 0.095);
  EXPECT_DOUBLE_EQ(checks[0].tolerance, 0.25);
  EXPECT_EQ(checks[0].cell, -1);
  EXPECT_FALSE(checks[0].higher_is_better);
  EXPECT_EQ(checks[1].cell, 2);
  EXPECT_TRUE(checks[1].higher_is_better);
  EXPECT_EQ(checks[2].sensor, "");  // a photo report's check
  EXPECT_EQ(checks[2].method, "");
  EXPECT_EQ(checks[2].metric, "fine.image_rmse_px");
}

TEST(RegressionCheckTest, AMalformedBaselineIsAnErrorNamingTheFile) {
  ScratchDir scratch;
  const auto error_of = [&](const std::string& text) {
    const std::string path = scratch.file("baseline.json");
    std::ofstream(path) << text;
    return testing::config_error_of([&] { load_baseline(path); });
  };
  const std::string file = scratch.file("baseline.json");
  EXPECT_EQ(error_of("{\"checks\": [").rfind(file + ": invalid JSON: ", 0), 0u);
  EXPECT_EQ(error_of("{\"checks\": []}"),
            file + ": checks: expected a non-empty list of {sensor, method, metric, value, tolerance}");
  EXPECT_EQ(
      error_of(R"({"checks": [{"sensor": "rear", "method": "gicp", "metric": "converged", "value": 1, "tolerance": 0},
                                    {"sensor": "rear", "method": "gicp", "metric": "converged", "value": "high"}]})"),
      file + ": checks[1]: expected sensor, method, metric (strings), value and tolerance (numbers)");
  EXPECT_EQ(error_of(R"({"checks": [{"sensor": "rear", "metric": "m", "value": 1, "tolerance": 0}]})"),
            file + ": checks[0]: expected sensor, method, metric (strings), value and tolerance (numbers)");
  EXPECT_EQ(error_of(R"({"checks": [{"metric": "", "value": 1, "tolerance": 0}]})"),
            file + ": checks[0].metric: expected a metric's name");
  EXPECT_EQ(
      error_of(R"({"checks": [{"sensor": "rear", "method": "gicp", "metric": "m", "value": 1, "tolerance": -1}]})"),
      file + ": checks[0].tolerance: expected a non-negative number");
  const std::string missing = scratch.file("missing.json");
  EXPECT_EQ(testing::config_error_of([&] { load_baseline(missing); }), missing + ": cannot open the baseline");
}

}  // namespace
}  // namespace granary::studies
