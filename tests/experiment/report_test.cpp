// End to end: the default experiment's report.md and report.json carry the paper's two tables,
// the truth table, the bound, map quality and the top views, with sane values.
#include "granary/experiment/report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/experiment.hpp"

namespace granary::experiment {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Each check reads the outputs of one run (ctest runs every test in its own process: one
// experiment for all checks keeps the suite fast).
void check_markdown(const fs::path& dir) {
  const std::string md = slurp(dir / "report.md");
  for (const char* heading :
       {"## Point-to-plane error and time", "## Cross-LiDAR planar consistency", "## Pose error against truth",
        "## Accuracy bound", "## Map quality", "![before](top_view_before.png)", "![after](top_view_after.png)"}) {
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  }
  // The first table: one row per method, column groups for both pair kinds.
  for (const char* row : {"| ICP |", "| Point-to-Plane ICP |", "| NDT |", "| GICP |"}) {
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }
  EXPECT_NE(md.find("sparse-dense (front -> top): One-way (m, the paper's)"), std::string::npos);
  EXPECT_NE(md.find("sparse-sparse (rear -> top): One-way (m, the paper's)"), std::string::npos);
  EXPECT_NE(md.find("The metric's floor"), std::string::npos);
  EXPECT_NE(md.find("| Pair | Method | Success | Converged |"), std::string::npos);
  // The rig in the reference's frame: each source one registration away from top.
  EXPECT_NE(md.find("## The rig against truth, in the reference's frame"), std::string::npos);
  EXPECT_NE(md.find("| GICP | front | 1 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| NDT | rear | 1 | "), std::string::npos) << md;
  // The second table: walls and grain for both pairs.
  EXPECT_NE(md.find("| sparse-dense: front -> top | Plane 1 (Wall) |"), std::string::npos) << md;
  EXPECT_NE(md.find("(Grain)"), std::string::npos);
  EXPECT_EQ(md.find("nan"), std::string::npos);
}

void check_json(const fs::path& dir) {
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  ASSERT_EQ(report["accuracy_bound"].size(), 2u);
  ASSERT_EQ(report["planar_consistency"].size(), 2u);
  for (const auto& bound : report["accuracy_bound"]) {
    ASSERT_TRUE(bound["valid"].get<bool>()) << bound["reason"];
    EXPECT_TRUE(bound["weak_directions"].empty()) << bound.dump();
    const std::string sensor = bound["sensor"];
    double rotation_std_deg = 0.0;
    double translation_std_m = 0.0;
    for (int k = 0; k < 3; ++k) {
      rotation_std_deg += std::pow(bound["rotation_std_deg"][k].get<double>(), 2);
      translation_std_m += std::pow(bound["translation_std_m"][k].get<double>(), 2);
    }
    rotation_std_deg = std::sqrt(rotation_std_deg);
    translation_std_m = std::sqrt(translation_std_m);
    // Thousands of returns with centimetre noise: well below a hundredth of a degree / a millimetre.
    EXPECT_GT(rotation_std_deg, 1e-5) << sensor;
    EXPECT_LT(rotation_std_deg, 0.02) << sensor;
    EXPECT_GT(translation_std_m, 1e-6) << sensor;
    EXPECT_LT(translation_std_m, 0.005) << sensor;
    for (const auto& r : report["results"]) {
      if (r["sensor"] != sensor || r["method"] != "gicp") continue;
      // GICP does not reach the bound (voxel grid, noisy target), but it is within reach of it.
      EXPECT_LE(r["rotation_error_deg"].get<double>(), 5 * rotation_std_deg + 0.3) << sensor;
      EXPECT_LE(r["translation_error_m"].get<double>(), 5 * translation_std_m + 0.03) << sensor;
      EXPECT_NEAR(r["bound_ratio"]["rotation"].get<double>(), r["rotation_error_deg"].get<double>() / rotation_std_deg,
                  1e-6 * r["bound_ratio"]["rotation"].get<double>())
          << sensor;
    }
  }
  // The point-to-plane error of every result is scored both ways round and is their average.
  for (const auto& r : report["results"]) {
    const double forward = r["point_to_plane_source_to_target_m"].get<double>();
    const double reverse = r["point_to_plane_target_to_source_m"].get<double>();
    EXPECT_GT(forward, 0.0) << r["sensor"] << " " << r["method"];
    EXPECT_GT(reverse, 0.0) << r["sensor"] << " " << r["method"];
    EXPECT_NEAR(r["point_to_plane_error_m"].get<double>(), 0.5 * (forward + reverse), 1e-12) << r["method"];
    EXPECT_GT(r["point_to_plane_scored_points"].get<std::size_t>(), r["source_points"].get<std::size_t>() / 2);
    // The floor: the truth scored on the same points, and the excess over it.
    const double floor = r["point_to_plane_truth_m"].get<double>();
    EXPECT_GT(floor, 0.0) << r["method"];
    EXPECT_NEAR(r["point_to_plane_excess_m"].get<double>(), r["point_to_plane_error_m"].get<double>() - floor, 1e-12);
    // Success is the truth's verdict: within 0.5 deg and 5 cm.
    EXPECT_EQ(r["success"].get<bool>(),
              r["rotation_error_deg"].get<double>() <= 0.5 && r["translation_error_m"].get<double>() <= 0.05)
        << r["method"];
  }
  for (const auto& pair : report["planar_consistency"]) {
    std::set<std::string> labels;
    for (const auto& plane : pair["truth_planes"]) {
      labels.insert(plane["label"].get<std::string>());
      EXPECT_LT(plane["normal_angle_error_deg"].get<double>(), 1.5) << plane.dump();
      EXPECT_LT(plane["source_to_target_distance_m"].get<double>(), 0.05) << plane.dump();
      EXPECT_LT(plane["target_truth_offset_m"].get<double>(), 0.02) << plane.dump();
    }
    EXPECT_TRUE(labels.count("wall")) << pair["sensor"];
    EXPECT_TRUE(labels.count("grain")) << pair["sensor"];
    EXPECT_FALSE(pair["ransac_planes"].empty()) << pair["sensor"];
  }
  std::map<std::string, double> mpv;
  for (const auto& m : report["map_quality"]["maps"]) mpv[m["extrinsics"]] = m["mean_plane_variance_m2"];
  EXPECT_LT(mpv.at("gicp"), mpv.at("initial"));
  EXPECT_LT(mpv.at("truth"), mpv.at("initial"));
  EXPECT_EQ(report["map_quality"]["radius_m"], 0.3);
}

void check_top_views(const fs::path& dir) {
  for (const char* f : {"top_view_before.png", "top_view_after.png"}) {
    const std::string bytes = slurp(dir / f);
    ASSERT_GT(bytes.size(), 1000u) << f;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << f;
  }
}

void check_extrinsics_round_trip(const fs::path& dir) {
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  const core::Extrinsics read = core::read_extrinsics_yaml((dir / "extrinsics_est.yaml").string());
  ASSERT_EQ(read.sensors.size(), 3u);
  for (const auto& e : read.sensors) {
    for (const auto& r : report["results"]) {
      if (r["sensor"] != e.sensor || r["method"] != "gicp") continue;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(e.T_base_sensor.translation()[k], r["T_base_sensor_est"]["xyz_m"][k].get<double>(), 1e-12);
      }
    }
  }
  // Written again and read back: the same transforms.
  const fs::path again = dir / "again.yaml";
  core::write_extrinsics_yaml(again.string(), read, "round trip");
  const core::Extrinsics reread = core::read_extrinsics_yaml(again.string());
  ASSERT_EQ(reread.sensors.size(), read.sensors.size());
  for (std::size_t i = 0; i < read.sensors.size(); ++i) {
    EXPECT_EQ(reread.sensors[i].sensor, read.sensors[i].sensor);
    EXPECT_TRUE(reread.sensors[i].T_base_sensor.isApprox(read.sensors[i].T_base_sensor, 1e-12));
  }
}

TEST(ReportTest, DefaultExperimentReportHasThePaperTablesTheTruthAndTheBound) {
  const fs::path dir = fs::temp_directory_path() / ("granary_report_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_outputs(run_experiment(default_experiment()), dir.string());
  check_markdown(dir);
  check_json(dir);
  check_top_views(dir);
  check_extrinsics_round_trip(dir);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace granary::experiment
