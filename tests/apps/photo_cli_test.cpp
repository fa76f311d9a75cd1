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
