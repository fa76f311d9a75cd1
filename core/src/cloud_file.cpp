#include "granary/core/cloud_file.hpp"

#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/exceptions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/file_name.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;

// PCL's readers trust the header (a garbage .pcd can crash PCDReader), so check it first: a PCD
// header names FIELDS including x, y, z and ends with a DATA line; a PLY file starts with "ply".
void check_header(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (ext == ".ply") {
    std::getline(in, line);
    if (line.rfind("ply", 0) != 0) throw ConfigError(path, 1, "", "expected a PLY file (first line 'ply')");
    return;
  }
  bool xyz = false;
  for (int n = 1; n <= 64 && std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "FIELDS") {
      std::string f;
      int found = 0;
      while (words >> f) found += (f == "x" || f == "y" || f == "z");
      xyz = found == 3;
    } else if (key == "DATA") {
      if (!xyz) throw ConfigError(path, n, "FIELDS", "expected fields x, y and z");
      return;
    } else if (key != "VERSION" && key != "SIZE" && key != "TYPE" && key != "COUNT" && key != "WIDTH" &&
               key != "HEIGHT" && key != "VIEWPOINT" && key != "POINTS") {
      throw ConfigError(path, n, "", "expected a PCD header line, got '" + line.substr(0, 40) + "'");
    }
  }
  throw ConfigError(path, 0, "", "expected a PCD header ending with a DATA line");
}

// One field of one point of a PCLPointCloud2 row, as a double.
double field_value(const std::uint8_t* row, const pcl::PCLPointField& f) {
  const std::uint8_t* at = row + f.offset;
  auto read = [at](auto v) {
    std::memcpy(&v, at, sizeof v);
    return static_cast<double>(v);
  };
  switch (f.datatype) {
    case pcl::PCLPointField::INT8:
      return read(std::int8_t{});
    case pcl::PCLPointField::UINT8:
      return read(std::uint8_t{});
    case pcl::PCLPointField::INT16:
      return read(std::int16_t{});
    case pcl::PCLPointField::UINT16:
      return read(std::uint16_t{});
    case pcl::PCLPointField::INT32:
      return read(std::int32_t{});
    case pcl::PCLPointField::UINT32:
      return read(std::uint32_t{});
    case pcl::PCLPointField::FLOAT32:
      return read(float{});
    case pcl::PCLPointField::FLOAT64:
      return read(double{});
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

// The file as PCL's generic cloud, after the checks that keep PCL's readers from crashing.
pcl::PCLPointCloud2 read_cloud_file(const std::string& path) {
  if (!fs::is_regular_file(path)) throw ConfigError(path, 0, "", "cannot open the cloud file");
  const std::string ext = lower_extension(path);
  if (ext != ".pcd" && ext != ".ply")
    throw ConfigError(path, 0, "", "expected a .pcd or .ply cloud, got '" + ext + "'");
  check_header(path, ext);
  pcl::PCLPointCloud2 raw;
  const int status = ext == ".pcd" ? pcl::PCDReader().read(path, raw) : pcl::PLYReader().read(path, raw);
  if (status < 0) throw ConfigError(path, 0, "", "cannot read the cloud (malformed " + ext.substr(1) + " file?)");
  return raw;
}

}  // namespace

Scan load_timed_scan(const std::string& path) {
  const pcl::PCLPointCloud2 raw = read_cloud_file(path);
  const pcl::PCLPointField* x = nullptr;
  const pcl::PCLPointField* y = nullptr;
  const pcl::PCLPointField* z = nullptr;
  const pcl::PCLPointField* time = nullptr;
  double time_scale = 1.0;
  for (const auto& f : raw.fields) {
    if (f.name == "x") x = &f;
    if (f.name == "y") y = &f;
    if (f.name == "z") z = &f;
    if (f.name == "time") time = &f, time_scale = 1.0;
    if (f.name == "t" && time == nullptr) time = &f, time_scale = 1e-9;
  }
  if (!x || !y || !z) throw ConfigError(path, 0, "", "expected fields x, y and z");
  if (!time) {
    throw ConfigError(path, 0, "", "expected a per-point time field to deskew ('time' in s or 't' in ns)");
  }
  Scan scan;
  const std::size_t n = static_cast<std::size_t>(raw.width) * raw.height;
  scan.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* row = raw.data.data() + i * raw.point_step;
    LidarPoint p;
    p.x = static_cast<float>(field_value(row, *x));
    p.y = static_cast<float>(field_value(row, *y));
    p.z = static_cast<float>(field_value(row, *z));
    p.time = static_cast<float>(time_scale * field_value(row, *time));
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.time)) scan.push_back(p);
  }
  if (scan.empty()) throw ConfigError(path, 0, "", "expected points with finite x, y, z and time; the cloud has none");
  return scan;
}

Cloud::Ptr load_cloud(const std::string& path) {
  Cloud raw;
  pcl::fromPCLPointCloud2(read_cloud_file(path), raw);
  auto cloud = pcl::make_shared<Cloud>();
  cloud->reserve(raw.size());
  for (const auto& p : raw) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) cloud->push_back(p);
  }
  if (cloud->empty()) throw ConfigError(path, 0, "", "expected points with finite x, y, z; the cloud has none");
  return cloud;
}

void write_scan_pcd(const std::string& path, const Scan& scan) {
  if (scan.empty()) {
    // PCL refuses to write an empty cloud, but an empty scan is a result worth keeping.
    write_file_atomically(path, pcl::PCDWriter::generateHeader(scan, 0) + "DATA ascii\n");
    return;
  }
  write_file_atomically(path, [&](const std::string& temp) {
    // PCL throws or returns an error, and prints its own lines; the one line is ours.
    const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    int rc = -1;
    try {
      rc = pcl::io::savePCDFileBinary(temp, scan);
    } catch (const pcl::PCLException&) {
    }
    pcl::console::setVerbosityLevel(verbosity);
    if (rc != 0) throw std::runtime_error(path + ": cannot write the PCD file (is the disk full?)");
  });
}

Scan read_scan_pcd(const std::string& path) {
  Scan scan;
  if (pcl::io::loadPCDFile(path, scan) != 0) throw std::runtime_error(path + ": cannot read PCD");
  return scan;
}

}  // namespace granary::core
