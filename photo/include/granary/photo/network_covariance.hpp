// The precision the network geometry allows: the covariance of the adjusted cameras (every EOP
// and the IOP/AP block) from the fine adjustment, and a check point's covariance propagated from
// its own image noise and from the cameras' covariance.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "granary/photo/fine_registration.hpp"

namespace granary::photo {

// Camera parameters in the order [EOP of image 0, ..., EOP of image N-1, IOP]; covariance in
// the blocks' units (rad, m, px, dimensionless). Empty when the normal equations are singular.
struct CameraCovariance {
  Eigen::MatrixXd covariance;
  bool valid() const { return covariance.size() > 0; }
};

// The covariance of the fine adjustment's last round (its planes and kept tie points) at its
// estimate: the inverse of the weighted normal equations, tie points eliminated.
CameraCovariance camera_covariance(const Network& network, const FineResult& fine, const FineSettings& settings);

struct PointCovariance {
  bool valid = false;
  Eigen::Matrix3d from_image_noise = Eigen::Matrix3d::Zero();  // cameras as adjusted, exact
  Eigen::Matrix3d from_cameras = Eigen::Matrix3d::Zero();      // the cameras' own uncertainty
  Eigen::Matrix3d total() const { return from_image_noise + from_cameras; }
};

// The covariance of the point triangulated at POINT_M from IMAGE_POINTS through CAMERAS, with
// image noise PIXEL_SIGMA_PX; the cameras' part is left zero when COVARIANCE is not valid.
PointCovariance point_covariance(const CameraSet& cameras, const CameraCovariance& covariance,
                                 const std::vector<ImagePoint>& image_points, const Eigen::Vector3d& point_m,
                                 double pixel_sigma_px);

}  // namespace granary::photo
