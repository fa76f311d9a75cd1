// The two observation equations of the bundle adjustment as Ceres cost functors: collinearity
// (an image point of an object point) and point-on-plane (an object point on a cloud plane).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>

#include "granary/photo/camera.hpp"

namespace granary::photo {

// Residual (projection - observed) / sigma, two values; blocks EOP, IOP, point.
struct CollinearityCost {
  Eigen::Vector2d observed;
  double width_px, height_px, sigma_px;

  template <class T>
  bool operator()(const T* eop, const T* iop, const T* point, T* residual) const {
    T pixel[2];
    project(eop, iop, point, width_px, height_px, pixel);
    residual[0] = (pixel[0] - T(observed.x())) / T(sigma_px);
    residual[1] = (pixel[1] - T(observed.y())) / T(sigma_px);
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector2d& observed, double width_px, double height_px,
                                     double sigma_px) {
    return new ceres::AutoDiffCostFunction<CollinearityCost, 2, kEopSize, kIopSize, 3>(
        new CollinearityCost{observed, width_px, height_px, sigma_px});
  }
};

// Residual n . (point - centroid) / sigma; block point. A second residual, always zero with a
// zero Jacobian row, makes every row block that holds a point two rows high, as the collinearity
// ones are: Ceres then eliminates the points with its fixed-size Schur kernel (2 x 3) instead of
// the dynamic one. It adds nothing to the cost, the normal equations or the redundancy.
class PointOnPlaneCost final : public ceres::SizedCostFunction<2, 3> {
 public:
  PointOnPlaneCost(const Eigen::Vector3d& normal, const Eigen::Vector3d& centroid, double sigma_m)
      : normal_(normal), centroid_(centroid), sigma_m_(sigma_m) {}

  static ceres::CostFunction* create(const Eigen::Vector3d& normal, const Eigen::Vector3d& centroid, double sigma_m) {
    return new PointOnPlaneCost(normal, centroid, sigma_m);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> point(parameters[0]);
    residuals[0] = normal_.dot(point - centroid_) / sigma_m_;
    residuals[1] = 0.0;
    if (jacobians && jacobians[0]) {
      for (int k = 0; k < 3; ++k) {
        jacobians[0][k] = normal_[k] / sigma_m_;
        jacobians[0][3 + k] = 0.0;
      }
    }
    return true;
  }

 private:
  Eigen::Vector3d normal_, centroid_;
  double sigma_m_;
};

// A weighted observation of an exterior orientation (a GNSS fix, a GCP resection): residuals the
// rotation log(R0^T R) and the centre difference, each over its sigma; block EOP.
struct EopPriorCost {
  EopBlock prior;
  double attitude_sigma_rad, position_sigma_m;

  template <class T>
  bool operator()(const T* eop, T* residual) const {
    T R[9], R0[9], D[9];
    ceres::AngleAxisToRotationMatrix(eop, ceres::ColumnMajorAdapter3x3(R));
    const T prior_aa[3] = {T(prior[0]), T(prior[1]), T(prior[2])};
    ceres::AngleAxisToRotationMatrix(prior_aa, ceres::ColumnMajorAdapter3x3(R0));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        D[r + 3 * c] = R0[0 + 3 * r] * R[0 + 3 * c] + R0[1 + 3 * r] * R[1 + 3 * c] + R0[2 + 3 * r] * R[2 + 3 * c];
    T delta[3];
    ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(static_cast<const T*>(D)), delta);
    for (int k = 0; k < 3; ++k) {
      residual[k] = delta[k] / T(attitude_sigma_rad);
      residual[3 + k] = (eop[3 + k] - T(prior[3 + k])) / T(position_sigma_m);
    }
    return true;
  }

  static ceres::CostFunction* create(const EopBlock& prior, double attitude_sigma_rad, double position_sigma_m) {
    return new ceres::AutoDiffCostFunction<EopPriorCost, 6, kEopSize>(
        new EopPriorCost{prior, attitude_sigma_rad, position_sigma_m});
  }
};

}  // namespace granary::photo
