// The plain xyz cloud that registration and the metrics work on, real or simulated.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace granary::core {

using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

}  // namespace granary::core
