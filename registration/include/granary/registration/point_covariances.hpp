// Each point's local surface: the covariance of its neighbourhood regularised into a plane
// (Segal et al. 2009, eigenvalues (epsilon, 1, 1)) and that plane's normal. Computed in parallel;
// each point's result depends on its neighbourhood alone, so not on the thread count.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "granary/registration/kdtree.hpp"
#include "granary/registration/native_settings.hpp"

namespace granary::registration {

struct SurfaceModel {
  std::vector<Eigen::Matrix3d> covariances;
  // Unit normals; zero where the neighbourhood held fewer than 3 points (and the covariance
  // is then the identity, which constrains nothing in particular).
  std::vector<Eigen::Vector3d> normals;
};

// k: the nearest neighbours taken (all of them for kNearestK, at least them for kRadius).
SurfaceModel estimate_surfaces(const Points& points, const KdTree& tree, int k, const NativeSettings& settings);

}  // namespace granary::registration
