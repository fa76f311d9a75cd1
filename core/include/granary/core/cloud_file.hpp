// Cloud files in and out: a user's PCD or PLY clouds (checked before PCL parses them) and
// granary's own scans as binary PCD with every truth field.
#pragma once

#include <cstdint>
#include <string>

#include "granary/core/lidar_point.hpp"
#include "granary/core/point_cloud.hpp"

namespace granary::core {

// Limits on a user's cloud file, checked against its header before anything is allocated: more
// points than any LiDAR scan or map granary registers, and coordinates (metres, in the sensor's
// frame) farther than any indoor or outdoor scene.
constexpr std::uint64_t kMaxCloudPoints = 50'000'000;
constexpr double kMaxCoordinateM = 1e6;

// A PCD or PLY file's xyz, stored as float or double (other fields ignored; points with a
// non-finite coordinate dropped). Throws ConfigError naming the file and the field when the file
// cannot be read, its header is malformed or disagrees with its size or data, x, y or z is
// missing or not a single float or double, a coordinate is beyond kMaxCoordinateM, or no point
// is finite.
Cloud::Ptr load_cloud(const std::string& path);

// The cloud with each point's time since the scan's start, from a field `time` (seconds, as
// granary and the Velodyne driver write it) or `t` (nanoseconds, as Ouster's driver writes it).
// Throws ConfigError naming the file when it has neither.
Scan load_timed_scan(const std::string& path);

// Writes a scan as binary PCD (an empty scan as an ASCII header alone); throws
// std::runtime_error naming the path on failure.
void write_scan_pcd(const std::string& path, const Scan& scan);
// Reads a PCD file granary wrote; throws std::runtime_error naming the path on failure.
Scan read_scan_pcd(const std::string& path);

}  // namespace granary::core
