#include "granary/core/cloud_file.hpp"

#include <pcl/console/print.h>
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
#include "granary/core/cloud_header_check.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/file_name.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;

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
  const std::uint64_t declared = ext == ".pcd" ? check_pcd_header(path) : check_ply_header(path);
  pcl::PCLPointCloud2 raw;
  int status = -1;
  try {
    status = ext == ".pcd" ? pcl::PCDReader().read(path, raw) : pcl::PLYReader().read(path, raw);
  } catch (const std::exception&) {
    // The checks above should leave PCL nothing to throw on (its readers throw what their
    // containers throw, in words of the standard library); if one slips through, it is still this line.
  }
  if (status < 0) throw ConfigError(path, 0, "", "cannot read the cloud (malformed " + ext.substr(1) + " file?)");
  const std::uint64_t read = static_cast<std::uint64_t>(raw.width) * raw.height;
  if (read != declared || raw.data.size() < read * raw.point_step) {
    throw ConfigError(path, 0, "",
                      "declares " + std::to_string(declared) + " points, the data holds " + std::to_string(read));
  }
  return raw;
}

struct XyzFields {
  const pcl::PCLPointField* x = nullptr;
  const pcl::PCLPointField* y = nullptr;
  const pcl::PCLPointField* z = nullptr;
};

XyzFields xyz_fields(const pcl::PCLPointCloud2& raw, const std::string& path) {
  XyzFields f;
  for (const auto& field : raw.fields) {
    if (field.name == "x") f.x = &field;
    if (field.name == "y") f.y = &field;
    if (field.name == "z") f.z = &field;
  }
  if (!f.x || !f.y || !f.z) throw ConfigError(path, 0, "", "expected fields x, y and z");
  return f;
}

// Point i's coordinates; false when one is not finite. A finite coordinate beyond the bound is
// an error: PCL's kd-tree aborts on such values, and no scene is that large.
bool read_xyz(const pcl::PCLPointCloud2& raw, const XyzFields& f, std::size_t i, const std::string& path, float& x,
              float& y, float& z) {
  const std::uint8_t* row = raw.data.data() + i * raw.point_step;
  const double v[3] = {field_value(row, *f.x), field_value(row, *f.y), field_value(row, *f.z)};
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(v[k])) return false;
    if (std::abs(v[k]) > kMaxCoordinateM) {
      std::ostringstream what;
      what << "expected coordinates within " << kMaxCoordinateM << " m, got "
           << "xyz"[k] << " = " << v[k];
      throw ConfigError(path, 0, "point " + std::to_string(i), what.str());
    }
  }
  x = static_cast<float>(v[0]);
  y = static_cast<float>(v[1]);
  z = static_cast<float>(v[2]);
  return true;
}

}  // namespace

Scan load_timed_scan(const std::string& path) {
  const pcl::PCLPointCloud2 raw = read_cloud_file(path);
  const XyzFields xyz = xyz_fields(raw, path);
  const pcl::PCLPointField* time = nullptr;
  double time_scale = 1.0;
  for (const auto& f : raw.fields) {
    if (f.name == "time") time = &f, time_scale = 1.0;
    if (f.name == "t" && time == nullptr) time = &f, time_scale = 1e-9;
  }
  if (!time) {
    throw ConfigError(path, 0, "", "expected a per-point time field to deskew ('time' in s or 't' in ns)");
  }
  Scan scan;
  const std::size_t n = static_cast<std::size_t>(raw.width) * raw.height;
  scan.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    LidarPoint p;
    if (!read_xyz(raw, xyz, i, path, p.x, p.y, p.z)) continue;
    p.time = static_cast<float>(time_scale * field_value(raw.data.data() + i * raw.point_step, *time));
    if (std::isfinite(p.time)) scan.push_back(p);
  }
  if (scan.empty()) throw ConfigError(path, 0, "", "expected points with finite x, y, z and time; the cloud has none");
  return scan;
}

Cloud::Ptr load_cloud(const std::string& path) {
  // Not pcl::fromPCLPointCloud2: it leaves a field zero when the file's type differs from the
  // point type's (double x, y, z as Open3D writes them), where this converts.
  const pcl::PCLPointCloud2 raw = read_cloud_file(path);
  const XyzFields xyz = xyz_fields(raw, path);
  const std::size_t n = static_cast<std::size_t>(raw.width) * raw.height;
  auto cloud = pcl::make_shared<Cloud>();
  cloud->reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Point p;
    if (read_xyz(raw, xyz, i, path, p.x, p.y, p.z)) cloud->push_back(p);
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
  pcl::PCLPointCloud2 blob;
  int version = 0;
  if (pcl::PCDReader().read(path, blob, scan.sensor_origin_, scan.sensor_orientation_, version) != 0) {
    throw std::runtime_error(path + ": cannot read PCD");
  }
  // What pcl::io::loadPCDFile does, but an empty scan stays empty: PCL's conversion binds a
  // reference to the first point of an empty cloud (undefined behaviour, UBSan's null check).
  if (blob.width * blob.height > 0) pcl::fromPCLPointCloud2(blob, scan);
  return scan;
}

}  // namespace granary::core
