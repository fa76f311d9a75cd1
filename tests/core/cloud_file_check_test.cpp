// A user's cloud files: float and double x, y, z read the same, from PCL's writer and from a
// second one (the PLY Open3D writes, by hand here); every malformed or lying header is a
// ConfigError naming the file and the field, before PCL allocates or reads anything.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "../config_error_of.hpp"
#include "../temp_path.hpp"
#include "granary/core/cloud_file.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;
using granary::testing::config_error_of;

// Points with float-exact coordinates, so that the double files hold the same values.
Cloud reference_points() {
  Cloud c;
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-30.0f, 30.0f);
  for (int i = 0; i < 500; ++i) c.push_back(Point(u(rng), u(rng), 0.1f * u(rng)));
  return c;
}

// The points as a PCLPointCloud2 with x, y, z of `datatype` (FLOAT32 or FLOAT64).
pcl::PCLPointCloud2 as_blob(const Cloud& c, std::uint8_t datatype) {
  pcl::PCLPointCloud2 b;
  const std::uint32_t bytes = datatype == pcl::PCLPointField::FLOAT64 ? 8 : 4;
  for (std::uint32_t k = 0; k < 3; ++k) {
    pcl::PCLPointField f;
    f.name = std::string(1, "xyz"[k]);
    f.offset = k * bytes;
    f.datatype = datatype;
    f.count = 1;
    b.fields.push_back(f);
  }
  b.width = static_cast<std::uint32_t>(c.size());
  b.height = 1;
  b.point_step = 3 * bytes;
  b.row_step = b.point_step * b.width;
  b.data.resize(b.row_step);
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      std::uint8_t* at = b.data.data() + i * b.point_step + k * bytes;
      const float v = c[i].data[k];
      if (bytes == 8) {
        const double d = v;
        std::memcpy(at, &d, 8);
      } else {
        std::memcpy(at, &v, 4);
      }
    }
  }
  return b;
}

// A PLY as Open3D writes it (binary little-endian doubles, or ASCII), written here by hand.
void write_open3d_style_ply(const std::string& path, const Cloud& c, bool binary, const std::string& type) {
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment Created by Open3D\n"
      << "element vertex " << c.size() << "\nproperty " << type << " x\nproperty " << type << " y\nproperty " << type
      << " z\nend_header\n";
  for (const auto& p : c) {
    const double v[3] = {p.x, p.y, p.z};
    if (binary) {
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    } else {
      out.precision(17);
      out << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
  }
}

class CloudFileCheckTest : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) {
    if (dir_.empty()) {
      dir_ = granary::testing::unique_temp_path("granary_cloud_check");
      fs::create_directories(dir_);
    }
    return (dir_ / name).string();
  }
  fs::path dir_;
};

void expect_same_points(const Cloud& a, const Cloud& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << what << " point " << i;
    ASSERT_EQ(a[i].y, b[i].y) << what << " point " << i;
    ASSERT_EQ(a[i].z, b[i].z) << what << " point " << i;
  }
}

TEST_F(CloudFileCheckTest, DoubleCoordinatesFromEveryWriterReadAsTheirFloatVersion) {
  const Cloud ref = reference_points();
  const pcl::PCLPointCloud2 f32 = as_blob(ref, pcl::PCLPointField::FLOAT32);
  const pcl::PCLPointCloud2 f64 = as_blob(ref, pcl::PCLPointField::FLOAT64);
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
  ASSERT_EQ(pcl::PCDWriter().writeBinary(file("f32.pcd"), f32, origin, q), 0);
  const Cloud::Ptr floats = load_cloud(file("f32.pcd"));
  expect_same_points(*floats, ref, "float PCD");
  ASSERT_EQ(pcl::PCDWriter().writeBinary(file("f64.pcd"), f64, origin, q), 0);
  ASSERT_EQ(pcl::PCDWriter().writeASCII(file("f64_ascii.pcd"), f64, origin, q, 10), 0);
  ASSERT_EQ(pcl::PCDWriter().writeBinaryCompressed(file("f64_compressed.pcd"), f64, origin, q), 0);
  ASSERT_EQ(pcl::PLYWriter().writeBinary(file("f64_pcl.ply"), f64, origin, q), 0);
  write_open3d_style_ply(file("open3d.ply"), ref, true, "double");
  write_open3d_style_ply(file("open3d_ascii.ply"), ref, false, "double");
  write_open3d_style_ply(file("float64.ply"), ref, true, "float64");
  for (const char* name : {"f64.pcd", "f64_ascii.pcd", "f64_compressed.pcd", "f64_pcl.ply", "open3d.ply",
                           "open3d_ascii.ply", "float64.ply"}) {
    expect_same_points(*load_cloud(file(name)), *floats, name);
  }
}

struct BadCloud {
  const char* name;
  std::string text;
  const char* expected;  // in what(), after the file name
};

const std::string kPcdHead = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
const std::string kPlyHead = "ply\nformat ascii 1.0\n";

// Over 80 lines because it is a table: one row per malformed cloud.
std::vector<BadCloud> bad_clouds() {
  return {
      {"int_x.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE I F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       "field x: expected one float or double (TYPE F, SIZE 4 or 8, COUNT 1), got TYPE I SIZE 4 COUNT 1"},
      {"size3.pcd", "VERSION .7\nFIELDS x y z\nSIZE 3 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       ":3: SIZE: expected 1, 2, 4 or 8 bytes for 'x', got 3"},
      {"bogus_size.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 four 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       ":3: SIZE: expected a whole number from 1 to 8, got 'four'"},
      {"count0.pcd", kPcdHead.substr(0, kPcdHead.size() - 6) + "0 1 1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       ":5: COUNT: expected a whole number from 1 to 65536, got '0'"},
      {"two_sizes.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       ":3: SIZE: expected 3 entries (one per field), got 2"},
      {"fields_after_data.pcd", kPcdHead + "WIDTH 1\nPOINTS 1\nDATA binary\n# data?\nFIELDS\n" + std::string(12, 'x'),
       "DATA: expected binary data after the DATA line; it starts with a header line ('FIELDS')"},
      // PCL's stream skips the blank before '#', takes the line as a comment and goes on to FIELDS.
      {"indented_comment_after_data.pcd",
       kPcdHead + "WIDTH 1\nPOINTS 1\nDATA binary\n \t#x y\n\v\nFIELDS\n" + std::string(12, 'x'),
       "DATA: expected binary data after the DATA line; it starts with a header line ('FIELDS')"},
      {"blank_line.pcd", "VERSION .7\n\r\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       ":2: expected a PCD header line, got one starting with a blank or a carriage return"},
      {"no_size.pcd", "VERSION .7\nFIELDS x y z\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       ":6: SIZE: expected a SIZE line before DATA"},
      {"no_width.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 0\nDATA binary\n",
       ":6: WIDTH: expected a WIDTH line before DATA"},
      {"no_z.pcd", "VERSION .7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n",
       "FIELDS: expected fields x, y and z"},
      {"short_ascii.pcd", kPcdHead + "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\n",
       "POINTS: declares 3 points, the data holds 2"},
      {"long_ascii.pcd", kPcdHead + "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n4 5 6\n",
       "POINTS: declares 1 points, the data holds more"},
      {"words.pcd", kPcdHead + "WIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n4 five 6\n",
       "point 1: expected a number, got 'five'"},
      {"four_values.pcd", kPcdHead + "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n", "point 0: expected 3 values, got 4"},
      {"huge.pcd", kPcdHead + "WIDTH 1000000000000\nPOINTS 1000000000000\nDATA binary\n",
       ":6: WIDTH: expected a whole number from 0 to 50000000, got '1000000000000'"},
      {"width_points.pcd", kPcdHead + "WIDTH 4\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n1 2 3\n1 2 3\n",
       "POINTS: expected WIDTH x HEIGHT = POINTS, got 4 x 1 and 3"},
      {"short_binary.pcd", kPcdHead + "WIDTH 1000\nPOINTS 1000\nDATA binary\n" + std::string(100, '\0'),
       "POINTS: declares 1000 points (12000 bytes), the file holds 100 bytes of data"},
      {"lying_compressed.pcd",
       kPcdHead + "WIDTH 40000000\nPOINTS 40000000\nDATA binary_compressed\n" + std::string("\x10\0\0\0\x10\0\0\0", 8) +
           std::string(16, 'a'),
       "DATA: expected binary_compressed data of 480000000 bytes uncompressed"},
      {"far.pcd", kPcdHead + "WIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n1e30 0 0\n",
       "point 1: expected coordinates within 1e+06 m, got x = 1e+30"},
      {"list_x.ply",
       kPlyHead + "element vertex 1\nproperty list uchar float x\nproperty float y\nproperty float z\n"
                  "end_header\n1 1 2 3\n",
       "vertex.x: expected a float or double property, got 'list float'"},
      {"char_x.ply",
       kPlyHead + "element vertex 1\nproperty char x\nproperty float y\nproperty float z\nend_header\n1 2 3\n",
       "vertex.x: expected a float or double property, got 'char'"},
      {"int_z.ply",
       kPlyHead + "element vertex 1\nproperty float x\nproperty float y\nproperty int z\nend_header\n1 2 3\n",
       "vertex.z: expected a float or double property, got 'int'"},
      {"no_xyz.ply", kPlyHead + "element vertex 1\nproperty float a\nend_header\n1\n",
       "vertex: expected properties x, y and z"},
      {"no_vertex.ply", kPlyHead + "element face 0\nproperty list uchar int vertex_indices\nend_header\n",
       "element vertex: expected a vertex element"},
      {"no_end_header.ply", kPlyHead + "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n",
       "expected a PLY header ending with end_header"},
      {"unknown_type.ply", kPlyHead + "element vertex 1\nproperty float128 x\nend_header\n",
       ":4: property: expected a PLY type, got 'float128'"},
      {"billion.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n" +
           std::string(12, '\0'),
       "element vertex: expected at most 50000000, got 1000000000"},
      {"million.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n" +
           std::string(12, '\0'),
       "element vertex: declares 1000000 vertices, which need at least 12000000 bytes; the file holds 12"},
      {"bad_count.ply", kPlyHead + "element vertex many\nproperty float x\nend_header\n",
       ":3: element: expected a whole number of elements, got 'many'"},
      {"no_format.ply",
       "ply\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n",
       "format: expected a format line before end_header"},
      // Found by fuzz_mesh_ply (tests/fuzz/regressions/): OpenMesh loops for ever on these.
      {"bad_version.ply", "ply\nformat ascii n1.0\nelement vertex 1\nproperty float x\nend_header\n",
       ":2: format: expected a version number, got 'n1.0'"},
      {"comment_first.ply", "ply\ncomment ascii x\nformat ascii 1.0\nend_header\n",
       ":2: format: expected a format line before end_header (right after 'ply')"},
      {"obj_info_keyword.ply", kPlyHead + "obj_info element vertex x\nend_header\n",
       ":3: obj_info: expected no PLY keyword in obj_info, got 'element'"},
      {"far.ply",
       kPlyHead + "element vertex 1\nproperty double x\nproperty double y\nproperty double z\n"
                  "end_header\n0 -2e7 0\n",
       "point 0: expected coordinates within 1e+06 m, got y = -2e+07"},
  };
}

TEST_F(CloudFileCheckTest, EveryMalformedOrLyingCloudIsAConfigErrorNamingFileAndField) {
  for (const BadCloud& c : bad_clouds()) {
    const std::string path = file(c.name);
    std::ofstream(path, std::ios::binary) << c.text;
    const std::string what = config_error_of([&] { load_cloud(path); });
    EXPECT_EQ(what.rfind(path, 0), 0u) << c.name << ": " << what;
    EXPECT_NE(what.find(c.expected), std::string::npos) << c.name << ": " << what;
  }
}

}  // namespace
}  // namespace granary::core
