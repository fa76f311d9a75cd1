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

}  // namespace
