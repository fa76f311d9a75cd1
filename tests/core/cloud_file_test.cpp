#include "granary/core/cloud_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../temp_path.hpp"
#include "granary/core/config_error.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;

Scan three_points() {
  Scan scan;
  for (int i = 0; i < 3; ++i) {
    LidarPoint p{};
    p.x = 1.0f + i;
    p.y = -2.0f;
    p.z = 0.5f * i;
    p.ring = static_cast<std::uint16_t>(i);
    p.time = 0.01f * i;
    p.plane_id = 7 - i;
    scan.push_back(p);
  }
  return scan;
}

class CloudFileTest : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove(path_); }
  std::string path(const std::string& extension) {
    path_ = granary::testing::unique_temp_path("granary_cloud", extension);
    return path_.string();
  }
  fs::path path_;
};

TEST_F(CloudFileTest, AScanWrittenAsPcdReadsBackWithEveryField) {
  const std::string file = path(".pcd");
  write_scan_pcd(file, three_points());
  const Scan back = read_scan_pcd(file);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_FLOAT_EQ(back[2].x, 3.0f);
  EXPECT_EQ(back[1].ring, 1);
  EXPECT_EQ(back[2].plane_id, 5);
  const Cloud::Ptr xyz = load_cloud(file);
  ASSERT_EQ(xyz->size(), 3u);
  EXPECT_FLOAT_EQ((*xyz)[1].y, -2.0f);
  const Scan timed = load_timed_scan(file);
  EXPECT_FLOAT_EQ(timed[2].time, 0.02f);
}

TEST_F(CloudFileTest, AnEmptyScanIsWrittenAndReadsBackEmpty) {
  const std::string file = path(".pcd");
  write_scan_pcd(file, Scan());
  EXPECT_TRUE(read_scan_pcd(file).empty());
}

TEST_F(CloudFileTest, NonFiniteCoordinatesAreDropped) {
  const std::string file = path(".pcd");
  std::ofstream(file) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                         "POINTS 2\nDATA ascii\n1 2 3\nnan 0 0\n";
  EXPECT_EQ(load_cloud(file)->size(), 1u);
}

TEST_F(CloudFileTest, AGarbageHeaderIsAConfigErrorNotAPclCrash) {
  const std::string file = path(".pcd");
  std::ofstream(file) << "hello world\n";
  EXPECT_THROW(load_cloud(file), ConfigError);
}

TEST_F(CloudFileTest, ACloudWithoutTimeCannotBeDeskewed) {
  const std::string file = path(".pcd");
  std::ofstream(file) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                         "POINTS 1\nDATA ascii\n1 2 3\n";
  try {
    load_timed_scan(file);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("time"), std::string::npos) << e.what();
  }
}

TEST_F(CloudFileTest, AnUnknownExtensionIsNamed) {
  const std::string file = path(".xyz");
  std::ofstream(file) << "1 2 3\n";
  try {
    load_cloud(file);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a .pcd or .ply cloud, got '.xyz'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace granary::core
