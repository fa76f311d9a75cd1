// Overlap-region cropping and voxel downsampling (the paper's section 2.5.2), both on PCL filters.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "granary/registration/cloud.hpp"

namespace granary::registration {

// An axis-aligned box in the frame the cloud is expressed in.
struct CropBox {
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(1e9);
};

// The indices of the points inside the box (PCL's CropBox, bounds included), ascending.
std::vector<int> indices_inside(const Cloud& cloud, const CropBox& box);

// One point per occupied voxel of edge `leaf_m` (the centroid of its points). Throws
// PipelineError naming `field` when the cloud's extent needs more voxels than PCL can index.
Cloud::Ptr voxel_downsample(const Cloud& cloud, double leaf_m, const std::string& field = "pipeline.voxel_leaf_m");

// Throws PipelineError naming `field` when a voxel grid of `cell_m` over `cloud` (PCL's
// VoxelGrid, NDT's cells) would need more cells than PCL's int indices hold.
void check_voxel_cells(const Cloud& cloud, double cell_m, const std::string& field);

}  // namespace granary::registration
