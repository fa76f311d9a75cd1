#include "granary/studies/axis_bias.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

using testing::ok_trial;
using testing::ScratchDir;

TEST(AxisStatsTest, MeanIntervalSpreadAndRmsOfKnownValues) {
  const AxisStats s = axis_stats({1.0, 2.0, 3.0, NAN});
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std, 1.0);
  EXPECT_NEAR(s.ci95, 4.303 / std::sqrt(3.0), 1e-12);  // Student's t, 2 degrees of freedom
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(14.0 / 3.0));
}

// A report row with signed errors and a fixed-point drift, and the pair's bound.
nlohmann::json report(double z_m, double pitch_deg, double drift_z_m) {
  nlohmann::json row = {{"sensor", "front"},
                        {"target", "top"},
                        {"method", "gicp"},
                        {"translation_error_xyz_m", {0.0, 0.0, z_m}},
                        {"rotation_error_rpy_deg", {0.0, pitch_deg, 0.0}},
                        {"fixed_point", {{"drift_xyz_m", {0.0, 0.0, drift_z_m}}, {"drift_rpy_deg", {0.0, 0.0, 0.0}}}}};
  nlohmann::json bound = {{"sensor", "front"},
                          {"target", "top"},
                          {"valid", true},
                          {"translation_std_m", {0.001, 0.001, 0.002}},
                          {"rotation_std_deg", {0.01, 0.01, 0.01}}};
  return {{"results", {row}}, {"accuracy_bound", {bound}}};
}

TEST(AxisBiasTest, SplitsEstimateAndFixedPointAndScalesByTheBound) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    store.set_meta("name", "hand");
    store.add_trial(ok_trial(0, 1, "{}"), report(0.010, 0.1, 0.004));
    store.add_trial(ok_trial(0, 2, "{}"), report(0.020, 0.3, 0.006));
  }
  const ResultsStore store(scratch.store(), StoreAccess::kReadOnly);
  const std::vector<AxisBiasRow> rows = axis_bias(store);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].of, "estimate");
  EXPECT_EQ(rows[1].of, "fixed_point");
  EXPECT_NEAR(rows[0].axes[2].mean, 0.015, 1e-12);
  EXPECT_NEAR(rows[0].axes[4].mean, 0.2, 1e-12);
  EXPECT_NEAR(rows[1].axes[2].mean, 0.005, 1e-12);
  EXPECT_NEAR(rows[0].bound[2], 0.002, 1e-12);
  const std::string md = axis_bias_markdown("hand", rows);
  EXPECT_NE(md.find("| 0 | front -> top | gicp | estimate | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("7.5 / 3.5"), std::string::npos) << md;  // z: bias 15 mm / 2 mm, spread 7.07 mm / 2 mm
}

}  // namespace
}  // namespace granary::studies
