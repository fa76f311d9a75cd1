// granary photo as a user runs it: the report files and both pictures, listed in the reports.
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "granary/core/png_image.hpp"

namespace {

using namespace granary::testing;

TEST_F(CliTest, PhotoWritesTheReportsAndBothPicturesAndListsThem) {
  write("small.yaml", "preset: close-range\nseed: 42\ntie_points: {count: 60, check_points: 20}\n");
  const Outcome r = granary("photo " + path("small.yaml") + " --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"residuals.png", "network.png"}) {
    EXPECT_TRUE(granary::core::is_whole_png(path("out/") + png)) << png;
    EXPECT_NE(slurp(dir / "out" / "report.md").find(std::string("(") + png + ")"), std::string::npos) << png;
  }
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
  EXPECT_EQ(j["pictures"], nlohmann::json({"residuals.png", "network.png"}));
  EXPECT_TRUE(j["fine"]["camera_covariance_valid"].get<bool>());
}

// The imagery registered to the LiDAR rig's merged scans at a calibration being judged: here the
// mechanical-measurement start `granary simulate` writes (about 2 deg and 5 cm per sensor).
TEST_F(CliTest, PhotoTakesTheRigsScansAtTheExtrinsicsOfAFile) {
  ASSERT_EQ(granary("simulate " + std::string(GRANARY_SOURCE_DIR) + "/experiments/default.yaml --out " + path("sim"))
                .exit_code,
            0);
  const std::string common = "preset: close-range\nseed: 44\ntie_points: {count: 60, check_points: 20}\n";
  write("truth.yaml", common + "reference: {source: rig}\n");
  write("init.yaml", common + "reference: {source: rig, extrinsics: sim/extrinsics_init.yaml}\n");
  const Outcome truth = granary("photo " + path("truth.yaml") + " --out " + path("truth"));
  const Outcome init = granary("photo " + path("init.yaml") + " --out " + path("init"));
  ASSERT_EQ(truth.exit_code, 0) << truth.err;
  ASSERT_EQ(init.exit_code, 0) << init.err;
  const nlohmann::json t = nlohmann::json::parse(slurp(dir / "truth" / "report.json"));
  const nlohmann::json i = nlohmann::json::parse(slurp(dir / "init" / "report.json"));
  EXPECT_EQ(t["reference"], nlohmann::json({{"source", "rig"}, {"extrinsics", "truth"}, {"rig", "default"}}));
  EXPECT_EQ(i["reference"]["extrinsics"], path("sim/extrinsics_init.yaml"));
  EXPECT_NE(slurp(dir / "init" / "report.md").find("the LiDAR rig's merged scans at " + path("sim/extrinsics_init.yaml")),
            std::string::npos);
  // The calibration error shows in the imagery's cameras, scored against truth.
  EXPECT_GT(i["fine"]["eop_error"]["position_rmse_m"].get<double>(),
            2.0 * t["fine"]["eop_error"]["position_rmse_m"].get<double>());
}

// The rig of another experiment file (four LiDARs): its sensors are simulated and merged, and an
// extrinsics file must name all four; one of the default rig's three is refused.
TEST_F(CliTest, PhotoTakesTheRigOfAnExperimentFile) {
  const std::string rig = std::string(GRANARY_SOURCE_DIR) + "/experiments/four_lidar.yaml";
  ASSERT_EQ(granary("simulate " + rig + " --out " + path("four")).exit_code, 0);
  ASSERT_EQ(granary("simulate " + std::string(GRANARY_SOURCE_DIR) + "/experiments/default.yaml --out " + path("three"))
                .exit_code,
            0);
  const std::string common = "preset: close-range\nseed: 45\ntie_points: {count: 60, check_points: 20}\n";
  write("four.yaml", common + "reference: {source: rig, rig: " + rig + ", extrinsics: four/extrinsics_init.yaml}\n");
  write("three.yaml", common + "reference: {source: rig, rig: " + rig + ", extrinsics: three/extrinsics_init.yaml}\n");
  const Outcome four = granary("photo " + path("four.yaml") + " --out " + path("four_out"));
  ASSERT_EQ(four.exit_code, 0) << four.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "four_out" / "report.json"));
  EXPECT_EQ(j["reference"]["rig"], rig);
  EXPECT_EQ(j["reference"]["extrinsics"], path("four/extrinsics_init.yaml"));
  EXPECT_GT(j["network"]["cloud_points"].get<double>(), 1000.0);
  EXPECT_NE(slurp(dir / "four_out" / "report.md").find(", the rig of " + rig), std::string::npos);
  const Outcome three = granary("photo " + path("three.yaml") + " --out " + path("three_out"));
  EXPECT_EQ(three.exit_code, 2);
  EXPECT_NE(three.err.find("sensors.side: expected an extrinsic for every sensor of the rig (top, front, side, rear)"),
            std::string::npos)
      << three.err;
}

TEST_F(CliTest, APhotoStudySweepsSummarizesAndIsGated) {
  write("noise.yaml", "name: noise\nphoto: close-range\noverrides:\n  tie_points: {count: 60, check_points: 20}\n"
                      "seeds: [7]\ngrid:\n  tie_points.pixel_noise_px: [0.25, 1.0]\n");
  ASSERT_EQ(granary("sweep " + path("noise.yaml") + " --out " + path("study") + " --quiet").exit_code, 0);
  const Outcome summary = granary("summarize " + path("study"));
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_NE(summary.out.find("photo study 'noise': 2 cells"), std::string::npos) << summary.out;
  EXPECT_EQ(slurp(dir / "study" / "summary.csv").rfind("cell,params,trials,converged_rate,", 0), 0u);
  EXPECT_NE(slurp(dir / "study" / "summary.md").find("| check / covariance |"), std::string::npos);
  write("gate.json", R"({"checks": [{"metric": "gross_recall_min", "value": 1, "tolerance": 0.5,
                                     "higher_is_better": true},
                                    {"metric": "fine_total_rmse_px_median", "value": 0.01, "tolerance": 0, "cell": 1}]})");
  const Outcome gate = granary("check " + path("study") + " --baseline " + path("gate.json"));
  EXPECT_EQ(gate.exit_code, 1);
  EXPECT_NE(gate.out.find("REGRESSION cell 1 fine_total_rmse_px_median: "), std::string::npos) << gate.out;
  EXPECT_NE(gate.out.find("1 of 2 checks pass"), std::string::npos) << gate.out;
}

TEST_F(CliTest, CheckGatesAPhotoReportOnItsFields) {
  write("small.yaml", "preset: close-range\nseed: 43\ntie_points: {count: 60, check_points: 20}\n");
  ASSERT_EQ(granary("photo " + path("small.yaml") + " --out " + path("out")).exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
  const double rmse_px = j["fine"]["total_xyz_px"]["rmse"].get<double>();
  write("pass.json", "{\"checks\": [{\"metric\": \"fine.total_xyz_px.rmse\", \"value\": " +
                         std::to_string(rmse_px + 1e-3) + ", \"tolerance\": 0}]}");
  const Outcome pass = granary("check " + path("out") + " --baseline " + path("pass.json"));
  EXPECT_EQ(pass.exit_code, 0) << pass.out << pass.err;
  EXPECT_NE(pass.out.find("1 of 1 checks pass"), std::string::npos) << pass.out;

  write("fail.json", "{\"checks\": [{\"metric\": \"fine.total_xyz_px.rmse\", \"value\": " +
                         std::to_string(rmse_px / 2) + ", \"tolerance\": 0}]}");
  const Outcome fail = granary("check " + path("out") + " --baseline " + path("fail.json"));
  EXPECT_EQ(fail.exit_code, 1) << fail.out << fail.err;
  EXPECT_NE(fail.out.find("REGRESSION fine.total_xyz_px.rmse: "), std::string::npos) << fail.out;

  std::filesystem::remove(dir / "out" / "network.png");  // a run that did not finish writing
  write("out/network.png", "not a png");
  EXPECT_EQ(granary("check " + path("out") + " --baseline " + path("pass.json")).exit_code, 1);
}

}  // namespace
