#include "granary/core/config_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../config_error_of.hpp"
#include "../temp_path.hpp"

namespace granary::core {
namespace {

using granary::testing::config_error_of;

TEST(ConfigErrorTest, NamesFileLineAndField) {
  const ConfigError e("rig.yaml", 7, "sensors.top.rate_hz", "expected a positive number, got '-1'");
  EXPECT_STREQ(e.what(), "rig.yaml:7: sensors.top.rate_hz: expected a positive number, got '-1'");
  EXPECT_EQ(e.line, 7);
  EXPECT_STREQ(ConfigError("a.yaml", 0, "", "cannot open the file").what(), "a.yaml: cannot open the file");
}

// A text file is read whole, but not without end: a device or an endless pipe is refused.
TEST(ConfigErrorTest, ATextFileIsReadWholeUpToItsLimit) {
  const std::string path = testing::unique_temp_path("text", ".yaml").string();
  std::ofstream(path) << "a: 1\nb: [2, 3]\n";
  EXPECT_EQ(read_text_file(path, "experiment"), "a: 1\nb: [2, 3]\n");
  std::filesystem::remove(path);
  try {
    read_text_file("/dev/zero", "experiment");
    ADD_FAILURE() << "an endless file was read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: experiment larger than 64 MiB (docs/limits.md)");
  }
}

TEST(MapReaderTest, ReadsNumbersWithinTheirRangeAndFallsBackWhenAbsent) {
  MapReader r("x.yaml", YAML::Load("{leaf_m: 0.2, count: 3, name: top}"), "pipeline");
  EXPECT_DOUBLE_EQ(r.positive("leaf_m", 1.0), 0.2);
  EXPECT_EQ(r.integer("count", 1, 1), 3);
  EXPECT_EQ(r.text("name", ""), "top");
  EXPECT_DOUBLE_EQ(r.number("absent", 4.5), 4.5);
  EXPECT_NO_THROW(r.reject_unknown());
}

TEST(MapReaderTest, AnOutOfRangeNumberNamesItsDottedFieldAndLine) {
  const std::string what = config_error_of([] {
    MapReader r("x.yaml", YAML::Load("a: 1\nleaf_m: -0.1\n"), "pipeline");
    r.positive("leaf_m", 1.0);
  });
  EXPECT_EQ(what, "x.yaml:2: pipeline.leaf_m: expected a positive number, got '-0.1'");
}

TEST(MapReaderTest, AnUnreadKeyIsRejectedSoThatATypoIsAnError) {
  const std::string what = config_error_of([] {
    MapReader r("x.yaml", YAML::Load("{leaf_m: 0.2, leaf_size: 0.3}"), "");
    r.positive("leaf_m", 1.0);
    r.reject_unknown();
  });
  EXPECT_NE(what.find("leaf_size"), std::string::npos) << what;
}

TEST(MapReaderTest, AScalarWhereAMapBelongsIsNamed) {
  const std::string what = config_error_of([] { MapReader("x.yaml", YAML::Load("5"), "scene"); });
  EXPECT_NE(what.find("scene: expected a map of fields"), std::string::npos) << what;
}

TEST(MapReaderTest, VectorsNeedTheirExactSize) {
  MapReader r("x.yaml", YAML::Load("{xyz_m: [1, 2, 3], uv: [1, 2, 3]}"), "");
  EXPECT_EQ(r.vec3("xyz_m", Eigen::Vector3d::Zero()), Eigen::Vector3d(1, 2, 3));
  EXPECT_NE(config_error_of([&] { r.vec2("uv", Eigen::Vector2d::Zero()); }), "");
}

TEST(ReadTextFileTest, AMissingFileIsAConfigErrorNamingIt) {
  EXPECT_EQ(config_error_of([] { read_text_file("/nonexistent/granary.yaml", "experiment file"); }),
            "/nonexistent/granary.yaml: cannot open the experiment file");
}

}  // namespace
}  // namespace granary::core
