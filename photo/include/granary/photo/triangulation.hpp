// Object points from their image points through known cameras: the rays' closest point, refined
// by Gauss-Newton on the collinearity residuals, and the covariance the image noise gives it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "granary/photo/camera.hpp"

namespace granary::photo {

struct ImagePoint {
  int image = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// The estimated network: one camera's interior block, each image's exterior block.
struct CameraSet {
  Camera camera;  // size and pitch; its interior is IOP
  IopBlock iop{};
  std::vector<EopBlock> eops;
};

struct Triangulated {
  bool valid = false;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();  // for a pixel sigma of 1 (scale by sigma^2)
  double rms_px = 0.0;                                      // of the image residuals
};

Triangulated triangulate(const CameraSet& cameras, const std::vector<ImagePoint>& points);

}  // namespace granary::photo
