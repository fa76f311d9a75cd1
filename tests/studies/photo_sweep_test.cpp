// Photo studies: a sweep spec with `photo:` runs `granary photo` trials, stores their reports,
// summarizes them per cell against truth and gates them, as the LiDAR studies are.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../config_error_of.hpp"
#include "granary/studies/photo_summary.hpp"
#include "granary/studies/regression_check.hpp"
#include "granary/studies/results_store.hpp"
#include "granary/studies/sweep.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

// Two cells of pixel noise, two seeds each, a small close-range network.
const char* const kSpec =
    "name: photo-noise\nphoto: close-range\noverrides:\n  tie_points: {count: 60, check_points: 20}\n"
    "seeds: [1000, 1001]\ngrid:\n  tie_points.pixel_noise_px: [0.25, 1.0]\n";

SweepOptions jobs(int n) {
  SweepOptions o;
  o.jobs = n;
  o.quiet = true;
  return o;
}

TEST(PhotoSweepTest, TheSpecComposesEachCellsPhotoExperimentAtEachSeed) {
  const SweepSpec spec = parse_sweep_spec(kSpec, "spec.yaml", ".");
  EXPECT_TRUE(spec.photo);
  const std::vector<SweepTrial> trials = spec.trials();
  ASSERT_EQ(trials.size(), 4u);
  EXPECT_EQ(trials[1].key, "c0-s1001");
  EXPECT_EQ(trials[1].photo.network.seed, 1001u);
  EXPECT_EQ(trials[1].photo.network.tie_point_count, 60);
  EXPECT_DOUBLE_EQ(trials[1].photo.network.pixel_noise_px, 0.25);
  EXPECT_DOUBLE_EQ(trials[3].photo.network.pixel_noise_px, 1.0);
  EXPECT_DOUBLE_EQ(trials[3].photo.fine.pixel_sigma_px, 1.0);  // derived from the cell's noise
  std::string uav = kSpec;
  uav.replace(uav.find("close-range"), 11, "uav");
  EXPECT_NE(spec.fingerprint(), parse_sweep_spec(uav, "spec.yaml", ".").fingerprint());
}

TEST(PhotoSweepTest, TheReadyMadeReferenceStudyComparesTheScanWithTheRig) {
  const SweepSpec spec = load_sweep_spec(std::string(GRANARY_SOURCE_DIR) + "/experiments/sweeps/photo_reference.yaml");
  const std::vector<SweepTrial> trials = spec.trials();
  ASSERT_EQ(trials.size(), 24u);
  EXPECT_EQ(trials[0].photo.reference, photo::ReferenceSource::kScanner);
  EXPECT_EQ(trials[12].photo.reference, photo::ReferenceSource::kRig);
  EXPECT_EQ(trials[12].photo.network.seed, 680u);
}

TEST(PhotoSweepTest, ASpecMixingTheKindsOrNamingABadFieldIsRefused) {
  const auto error_of = [](const std::string& yaml) {
    return testing::config_error_of([&] { parse_sweep_spec(yaml, "spec.yaml", "."); });
  };
  EXPECT_EQ(error_of("photo: uav\nexperiment: default\n"), "spec.yaml:1: photo: expected experiment or photo, not both");
  EXPECT_EQ(error_of("photo: uav\nevaluation: [pose]\n"),
            "spec.yaml:2: evaluation: is a LiDAR study's: a photo trial scores everything");
  EXPECT_EQ(error_of("photo: drone.yaml\n"),
            "spec.yaml:1: photo: expected close-range, uav or a readable photo experiment file, got 'drone.yaml'");
  testing::ScratchDir scratch("photo_sweep_list");
  std::ofstream(scratch.file("list.yaml")) << "[1, 2]\n";
  EXPECT_EQ(testing::config_error_of([&] { parse_sweep_spec("photo: list.yaml\n", "spec.yaml", scratch.dir()); }),
            "spec.yaml:1: photo: expected a file holding a map of photo fields");
  EXPECT_EQ(testing::config_error_of([&] { parse_sweep_spec("experiment: list.yaml\n", "spec.yaml", scratch.dir()); }),
            "spec.yaml:1: experiment: expected a file holding a map of experiment fields");
  EXPECT_EQ(error_of("photo: uav\ngrid:\n  tie_points.gross_fraction: [0.1, 0.7]\n"),
            "spec.yaml (cell 1: tie_points.gross_fraction=0.7): tie_points.gross_fraction: expected a fraction in "
            "[0, 0.49], got '0.7'");
}

TEST(PhotoSweepTest, StoresSummarizesAndGatesTheTrialsWhateverTheJobs) {
  testing::ScratchDir one("photo_sweep_one"), two("photo_sweep_two");
  const SweepSpec spec = parse_sweep_spec(kSpec, "spec.yaml", ".");
  EXPECT_EQ(run_sweep(spec, one.dir(), jobs(1)).failed, 0u);
  EXPECT_EQ(run_sweep(spec, two.dir(), jobs(2)).failed, 0u);
  const ResultsStore a(one.store(), StoreAccess::kReadOnly), b(two.store(), StoreAccess::kReadOnly);
  ASSERT_TRUE(is_photo_store(a));
  const auto reports = a.reports();
  ASSERT_EQ(reports.size(), 4u);
  EXPECT_EQ(reports, b.reports());  // the same numbers, one job or two
  EXPECT_EQ(reports[0].second["kind"], "photo");

  // The summary is the reports' numbers: cell 1's median of two fine RMSEs is their mean.
  const std::vector<PhotoCellSummary> rows = photo_summary(a);
  ASSERT_EQ(rows.size(), 2u);
  const double f2 = reports[2].second["fine"]["total_xyz_px"]["rmse"].get<double>();
  const double f3 = reports[3].second["fine"]["total_xyz_px"]["rmse"].get<double>();
  EXPECT_DOUBLE_EQ(rows[1].fine_total_rmse_px_median, 0.5 * (f2 + f3));
  EXPECT_DOUBLE_EQ(rows[1].fine_total_rmse_px_max, std::max(f2, f3));
  const auto sq = [&](int i, const char* key) { return std::pow(reports[i].second["fine"][key].get<double>(), 2); };
  EXPECT_NEAR(rows[1].check_ratio_pooled,
              std::sqrt((sq(2, "check_rmse_m") + sq(3, "check_rmse_m")) /
                        (sq(2, "check_predicted_rmse_m") + sq(3, "check_predicted_rmse_m"))),
              1e-12);
  // Four times the pixel noise: the fine errors grow with it.
  EXPECT_GT(rows[1].fine_total_rmse_px_median, 2.0 * rows[0].fine_total_rmse_px_median);

  const BaselineCheck tight{"", "", -1, "fine_total_rmse_px_median", rows[0].fine_total_rmse_px_median, 0.0, false};
  const std::vector<Regression> r = check_against_baseline(one.dir(), {tight});
  ASSERT_EQ(r.size(), 1u);  // cell 1 regresses against cell 0's value
  EXPECT_EQ(r[0].what, "cell 1 fine_total_rmse_px_median");
  BaselineCheck cell0 = tight;
  cell0.cell = 0;
  EXPECT_TRUE(check_against_baseline(one.dir(), {cell0}).empty());
  EXPECT_EQ(testing::config_error_of([&] {
              check_against_baseline(one.dir(), {BaselineCheck{"", "", -1, "rotation_median_deg", 1.0, 0.0, false}});
            }),
            one.dir() + ": rotation_median_deg: expected a photo summary column (fine_total_rmse_px_median, "
                        "check_ratio_pooled, ...)");
}

}  // namespace
}  // namespace granary::studies
