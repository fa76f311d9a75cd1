// The cloud type the registration layer works on (core's xyz cloud), and rigid transforms of it.
#pragma once

#include <Eigen/Geometry>

#include "granary/core/point_cloud.hpp"

namespace granary::registration {

using Point = core::Point;
using Cloud = core::Cloud;

// Returns T * cloud (each point p -> T p).
Cloud::Ptr transformed(const Cloud& cloud, const Eigen::Isometry3d& T);

}  // namespace granary::registration
