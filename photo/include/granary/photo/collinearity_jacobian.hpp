// The collinearity projection with its analytic Jacobians in the exterior block (angle-axis,
// centre), the interior block (c, x0, y0, K1 K2 K3 P1 P2) and the object point: the bundle
// adjustment's cost evaluated without automatic derivatives, which were a third of its time
// (docs/benchmarks.md, "Imagery network fine registration").
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>

#include "granary/photo/camera.hpp"

namespace granary::photo {

using EopJacobian = Eigen::Matrix<double, 2, kEopSize, Eigen::RowMajor>;
using IopJacobian = Eigen::Matrix<double, 2, kIopSize, Eigen::RowMajor>;
using PointJacobian = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;

// The pixel of POINT_WORLD, as project() gives it, and d(pixel)/d(block) for each non-null
// Jacobian. Returns false when the point is behind the camera (the pixel is still written).
bool project_with_jacobians(const double* eop, const double* iop, const double* point_world, double width_px,
                            double height_px, double* pixel, EopJacobian* J_eop, IopJacobian* J_iop,
                            PointJacobian* J_point);

// The collinearity residual of CollinearityCost, (projection - observed) / sigma, with analytic
// Jacobians; blocks EOP, IOP, point.
class AnalyticCollinearityCost final : public ceres::SizedCostFunction<2, kEopSize, kIopSize, 3> {
 public:
  AnalyticCollinearityCost(const Eigen::Vector2d& observed, double width_px, double height_px, double sigma_px)
      : observed_(observed), width_px_(width_px), height_px_(height_px), sigma_px_(sigma_px) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Vector2d observed_;
  double width_px_, height_px_, sigma_px_;
};

}  // namespace granary::photo
