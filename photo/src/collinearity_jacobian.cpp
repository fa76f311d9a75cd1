#include "granary/photo/collinearity_jacobian.hpp"

#include "granary/core/so3.hpp"

namespace granary::photo {

bool project_with_jacobians(const double* eop, const double* iop, const double* point_world, double width_px,
                            double height_px, double* pixel, EopJacobian* J_eop, IopJacobian* J_iop,
                            PointJacobian* J_point) {
  const Eigen::Map<const Eigen::Vector3d> w(eop);
  Eigen::Matrix3d R;
  ceres::AngleAxisToRotationMatrix(eop, ceres::ColumnMajorAdapter3x3(R.data()));
  const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(point_world) - Eigen::Map<const Eigen::Vector3d>(eop + 3);
  const Eigen::Vector3d p = R * d;
  const double x = p.x() / p.z();
  const double y = p.y() / p.z();
  double dx, dy;
  brown_distortion(iop, x, y, &dx, &dy);
  const double c = iop[0];
  pixel[0] = 0.5 * width_px + iop[1] + c * (x + dx);
  pixel[1] = 0.5 * height_px + iop[2] + c * (y + dy);

  const double r2 = x * x + y * y;
  const double radial = iop[3] * r2 + iop[4] * r2 * r2 + iop[5] * r2 * r2 * r2;
  if (J_iop) {
    J_iop->row(0) << x + dx, 1.0, 0.0, c * x * r2, c * x * r2 * r2, c * x * r2 * r2 * r2, c * (r2 + 2.0 * x * x),
        c * 2.0 * x * y;
    J_iop->row(1) << y + dy, 0.0, 1.0, c * y * r2, c * y * r2 * r2, c * y * r2 * r2 * r2, c * 2.0 * x * y,
        c * (r2 + 2.0 * y * y);
  }
  if (!J_eop && !J_point) return p.z() > 0.0;
  // d(pixel)/d(x, y), then d(x, y)/dp, then p's derivatives.
  const double dradial = iop[3] + 2.0 * iop[4] * r2 + 3.0 * iop[5] * r2 * r2;  // d radial / d r2
  const double p1 = iop[6], p2 = iop[7];
  Eigen::Matrix2d M;
  M << 1.0 + radial + 2.0 * x * x * dradial + 6.0 * p1 * x + 2.0 * p2 * y,
      2.0 * x * y * dradial + 2.0 * p1 * y + 2.0 * p2 * x,  //
      2.0 * x * y * dradial + 2.0 * p2 * x + 2.0 * p1 * y,
      1.0 + radial + 2.0 * y * y * dradial + 6.0 * p2 * y + 2.0 * p1 * x;
  Eigen::Matrix<double, 2, 3> N;
  N << 1.0 / p.z(), 0.0, -x / p.z(), 0.0, 1.0 / p.z(), -y / p.z();
  const Eigen::Matrix<double, 2, 3> MN = c * M * N;
  const Eigen::Matrix<double, 2, 3> J_p = MN * R;  // d(pixel)/d(point), and minus d/d(centre)
  if (J_point) *J_point = J_p;
  if (J_eop) {
    J_eop->leftCols<3>() = -MN * core::hat(p) * core::so3_left_jacobian(w);
    J_eop->rightCols<3>() = -J_p;
  }
  return p.z() > 0.0;
}

bool AnalyticCollinearityCost::Evaluate(double const* const* parameters, double* residuals,
                                        double** jacobians) const {
  double pixel[2];
  EopJacobian J_eop;
  IopJacobian J_iop;
  PointJacobian J_point;
  const bool want = jacobians != nullptr;
  project_with_jacobians(parameters[0], parameters[1], parameters[2], width_px_, height_px_, pixel,
                         want && jacobians[0] ? &J_eop : nullptr, want && jacobians[1] ? &J_iop : nullptr,
                         want && jacobians[2] ? &J_point : nullptr);
  const double inv = 1.0 / sigma_px_;
  residuals[0] = (pixel[0] - observed_.x()) * inv;
  residuals[1] = (pixel[1] - observed_.y()) * inv;
  if (!want) return true;
  if (jacobians[0]) Eigen::Map<EopJacobian>{jacobians[0]} = J_eop * inv;
  if (jacobians[1]) Eigen::Map<IopJacobian>{jacobians[1]} = J_iop * inv;
  if (jacobians[2]) Eigen::Map<PointJacobian>{jacobians[2]} = J_point * inv;
  return true;
}

}  // namespace granary::photo
