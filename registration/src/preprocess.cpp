#include "granary/registration/preprocess.hpp"

#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>

#include <pcl/common/common.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "granary/registration/pipeline.hpp"

namespace granary::registration {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

std::vector<int> indices_inside(const Cloud& cloud, const CropBox& box) {
  pcl::CropBox<Point> filter;
  filter.setInputCloud(pcl::make_shared<Cloud>(cloud));
  filter.setMin(Eigen::Vector4f(box.min_m.x(), box.min_m.y(), box.min_m.z(), 1.0f));
  filter.setMax(Eigen::Vector4f(box.max_m.x(), box.max_m.y(), box.max_m.z(), 1.0f));
  pcl::Indices kept;
  filter.filter(kept);
  return {kept.begin(), kept.end()};
}

void check_voxel_cells(const Cloud& cloud, double cell_m, const std::string& field) {
  if (cloud.empty()) return;
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(cloud, lo, hi);
  double cells = 1.0;
  for (int i = 0; i < 3; ++i) cells *= std::floor(hi[i] / cell_m) - std::floor(lo[i] / cell_m) + 1.0;
  // PCL's voxel grids index cells with an int: more cells overflow it (and write out of bounds).
  constexpr double kMaxCells = static_cast<double>(std::numeric_limits<int>::max());
  if (cells > kMaxCells) {
    const Eigen::Vector3d extent = (hi - lo).head<3>().cast<double>();
    const double least =
        std::cbrt(std::max(extent.x(), 1e-3) * std::max(extent.y(), 1e-3) * std::max(extent.z(), 1e-3) / kMaxCells);
    throw PipelineError(
        field + ": a cell of " + format_number(cell_m) + " m over a cloud of " + format_number(extent.x()) + " x " +
        format_number(extent.y()) + " x " + format_number(extent.z()) +
        " m needs more cells than PCL's voxel grid can index; expected at least about " + format_number(least) + " m");
  }
}

Cloud::Ptr voxel_downsample(const Cloud& cloud, double leaf_m, const std::string& field) {
  if (!(leaf_m > 0.0)) throw std::invalid_argument("voxel_downsample: leaf_m must be positive");
  auto out = pcl::make_shared<Cloud>();
  if (cloud.empty()) return out;
  check_voxel_cells(cloud, leaf_m, field);
  auto input = pcl::make_shared<Cloud>(cloud);
  pcl::VoxelGrid<Point> filter;
  filter.setInputCloud(input);
  const auto leaf = static_cast<float>(leaf_m);
  filter.setLeafSize(leaf, leaf, leaf);
  filter.filter(*out);
  return out;
}

}  // namespace granary::registration
