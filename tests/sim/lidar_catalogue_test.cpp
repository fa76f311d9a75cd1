// The YAML catalogue: every listed sensor loads with its datasheet pattern; model files, pattern
// CSVs and overrides; bad input names file, line and field.
#include "granary/sim/lidar_catalogue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../temp_path.hpp"
#include "granary/core/pose.hpp"

namespace granary::sim {
namespace {

namespace fs = std::filesystem;

TEST(LidarCatalogueTest, EveryListedSensorIsThere) {
  for (const char* name : {"vlp16", "rs16", "os1_64", "os1_128", "xt32", "livox_mid70", "livox_avia", "livox_mid360"}) {
    const auto m = lidar_model_by_name(name);
    ASSERT_TRUE(m.has_value()) << name;
    EXPECT_EQ(m->name, name);
    EXPECT_NO_THROW(m->validate()) << name;
  }
  EXPECT_EQ(lidar_model_names().size(), 8u);
  EXPECT_FALSE(lidar_model_by_name("vlp-17").has_value());
}

TEST(LidarCatalogueTest, BeamsPerFrameFollowTheDatasheets) {
  auto beams = [](const char* name) { return BeamGenerator(*lidar_model_by_name(name)).size(); };
  EXPECT_EQ(beams("vlp16"), 16u * 1800u);  // 0.2 deg at 10 Hz
  EXPECT_EQ(beams("rs16"), 16u * 1800u);
  EXPECT_EQ(beams("os1_64"), 64u * 1024u);
  EXPECT_EQ(beams("os1_128"), 128u * 2048u);  // 262,144
  EXPECT_EQ(beams("xt32"), 32u * 2000u);      // 0.18 deg
  EXPECT_EQ(beams("livox_mid70"), 50000u);    // 100k pts/s x 0.5 s
  EXPECT_EQ(beams("livox_avia"), 24000u);     // 240k pts/s x 0.1 s
  EXPECT_EQ(beams("livox_mid360"), 20000u);   // 200k pts/s x 0.1 s
}

TEST(LidarCatalogueTest, OusterVerticalFieldsOfView) {
  for (auto [name, fov_deg, lasers] : {std::tuple{"os1_64", 33.2, 64u}, std::tuple{"os1_128", 45.0, 128u}}) {
    const LidarModel m = *lidar_model_by_name(name);
    ASSERT_EQ(m.spinning.elevations_rad.size(), lasers);
    const auto [lo, hi] = std::minmax_element(m.spinning.elevations_rad.begin(), m.spinning.elevations_rad.end());
    EXPECT_NEAR(core::rad_to_deg(*hi - *lo), fov_deg, 1e-9) << name;
  }
}

TEST(LidarCatalogueTest, OverridesChangeColumnsIntegrationAndPhysics) {
  LidarModel os1 = *lidar_model_by_name("os1_128");
  apply_lidar_overrides(os1, YAML::Load("{columns: 512, range_noise_sigma_m: 0.03, return_rule: mean}"), "x.yaml", "s");
  EXPECT_EQ(BeamGenerator(os1).size(), 128u * 512u);
  EXPECT_EQ(os1.physics.range_noise_sigma_m, 0.03);
  EXPECT_EQ(os1.physics.return_rule, ReturnRule::kMean);
  LidarModel avia = *lidar_model_by_name("livox_avia");
  apply_lidar_overrides(avia, YAML::Load("{integration_time_s: 1.0, reflectivity: {grain: 0.2}}"), "x.yaml", "s");
  EXPECT_EQ(BeamGenerator(avia).size(), 240000u);
  EXPECT_EQ(avia.physics.reflectivity[1], 0.2);
  try {
    apply_lidar_overrides(avia, YAML::Load("{columns: 512}"), "x.yaml", "sensors[1]");
    FAIL() << "columns on a Risley model";
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(e.field, "sensors[1].columns");
  }
}

TEST(LidarCatalogueTest, BadOverridesNameFileLineAndField) {
  LidarModel m = *lidar_model_by_name("vlp16");
  try {
    apply_lidar_overrides(m, YAML::Load("range_noise_sigma_m: 0.01\nreturn_rule: loudest\n"), "exp.yaml",
                          "sensors[0].physics");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("exp.yaml:2: sensors[0].physics.return_rule: expected one of first", 0), 0u)
        << e.what();
  }
  EXPECT_THROW(apply_lidar_overrides(m, YAML::Load("{dust_rate: 0.1}"), "exp.yaml", "p"), core::ConfigError);
  EXPECT_THROW(apply_lidar_overrides(m, YAML::Load("{max_returns: 4}"), "exp.yaml", "p"), core::ConfigError);
}

class LidarModelFileTest : public ::testing::Test {
 protected:
  fs::path dir = granary::testing::unique_temp_path("granary_lidar_model_file");
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
};

TEST_F(LidarModelFileTest, GenericSpinningSensorFromAnElevationTable) {
  write("my.yaml",
        "name: four_beams\ndensity: sparse\npattern: spinning\nelevations_deg: [-10, 0, 10, 20]\n"
        "columns: 360\nphysics: {range_noise_sigma_m: 0.0, max_range_m: 30}\n");
  const LidarModel m = load_lidar_model((dir / "my.yaml").string());
  EXPECT_EQ(m.name, "four_beams");
  EXPECT_EQ(BeamGenerator(m).size(), 4u * 360u);
  EXPECT_EQ(m.physics.max_range_m, 30.0);
}

TEST_F(LidarModelFileTest, PatternCsvInLivoxLayout) {
  // time_s, azimuth_deg, zenith_deg (from +z), optional ring; a header line is skipped.
  write("pattern.csv", "Time/s,Azimuth/deg,Zenith/deg\n0.0,0,90\n0.001,90,90\n0.002,0,45,3\n");
  const LidarModel m = resolve_lidar_model("pattern.csv", dir.string(), "exp.yaml", 4, "sensors[0].model");
  const auto beams = scan_beams(m);
  ASSERT_EQ(beams.size(), 3u);
  EXPECT_TRUE(beams[0].direction.isApprox(Eigen::Vector3d::UnitX(), 1e-6));
  EXPECT_TRUE(beams[1].direction.isApprox(Eigen::Vector3d::UnitY(), 1e-6));
  EXPECT_TRUE(beams[2].direction.isApprox(Eigen::Vector3d(1, 0, 1).normalized(), 1e-6));
  EXPECT_EQ(beams[2].ring, 3);
  EXPECT_FLOAT_EQ(beams[1].time_s, 0.001f);
  // The same CSV behind a model file, cut to an integration window.
  write("csv_model.yaml", "pattern: table\npattern_csv: pattern.csv\nintegration_time_s: 0.0015\ndensity: dense\n");
  EXPECT_EQ(scan_beams(load_lidar_model((dir / "csv_model.yaml").string())).size(), 2u);
}

TEST_F(LidarModelFileTest, BadModelFilesNameTheField) {
  write("bad.yaml", "pattern: spinning\nelevations_deg: [0, 1]\ncolumns: -3\n");
  try {
    load_lidar_model((dir / "bad.yaml").string());
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:3: columns: expected an integer"), std::string::npos) << e.what();
  }
  write("bad.csv", "0,0,90\n0.1,zero,90\n");
  EXPECT_THROW(load_lidar_model((dir / "bad.csv").string()), core::ConfigError);
  EXPECT_THROW(resolve_lidar_model("nope", dir.string(), "exp.yaml", 3, "sensors[0].model"), core::ConfigError);
}

}  // namespace
}  // namespace granary::sim
