// A LiDAR return in the sensor's own frame: a simulated one carries its truth (label, plane id),
// a real one its time for deskewing. Registered as a PCL point type so scans are pcl::PointCloud
// and write to PCD with fields x y z intensity ring time label plane_id.
#pragma once

#define PCL_NO_PRECOMPILE
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>

namespace granary::core {

// 32 bytes, two 16-byte halves: x y z intensity | ring time label plane_id (PCL's
// PCL_ADD_POINT4D would pad x y z to 16 bytes and the point to 48; a dense frame writes a third
// less without it). An aggregate, so that a value-initialised point is all zero bytes, padding
// included, and scans compare byte for byte (the PCD file packs the fields, without padding).
struct EIGEN_ALIGN16 LidarPoint {
  float x, y, z;          // metres (sensor frame)
  float intensity;        // Lambertian return strength, 0 .. 100
  std::uint16_t ring;     // laser index sorted by elevation
  float time;             // seconds since the start of the scan
  std::uint16_t label;    // scenes::SemanticClass of the face hit
  std::int32_t plane_id;  // the face's analytic plane id, -1 if none

  Eigen::Map<Eigen::Vector3f> getVector3fMap() { return Eigen::Map<Eigen::Vector3f>(&x); }
  Eigen::Map<const Eigen::Vector3f> getVector3fMap() const { return Eigen::Map<const Eigen::Vector3f>(&x); }
};
static_assert(sizeof(LidarPoint) == 32 && offsetof(LidarPoint, y) == 4 && offsetof(LidarPoint, z) == 8);

using Scan = pcl::PointCloud<LidarPoint>;

}  // namespace granary::core

POINT_CLOUD_REGISTER_POINT_STRUCT(granary::core::LidarPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity, intensity)(std::uint16_t,
                                                                                                       ring, ring)(
                                      float, time, time)(std::uint16_t, label, label)(std::int32_t, plane_id, plane_id))
