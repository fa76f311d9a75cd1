// The residuals of the native engine and their analytic Jacobians with respect to a right
// perturbation T * exp(delta), delta rotation first (se3.hpp). Both methods share one residual,
// r = q - T p, weighted by an information matrix: GICP's (C_q + R C_p R^T)^-1, or n n^T for
// point-to-plane, whose scalar residual n . (q - T p) is given too.
#pragma once

#include "granary/registration/se3.hpp"

namespace granary::registration {

inline Eigen::Vector3d point_residual(const Eigen::Isometry3d& T_target_source, const Eigen::Vector3d& p_source,
                                      const Eigen::Vector3d& q_target) {
  return q_target - T_target_source * p_source;
}

// d(q - T exp(delta) p)/d(delta) at delta = 0: T exp(delta) p = T p - R hat(p) omega + R v.
inline Eigen::Matrix<double, 3, 6> point_jacobian(const Eigen::Isometry3d& T_target_source,
                                                  const Eigen::Vector3d& p_source) {
  Eigen::Matrix<double, 3, 6> J;
  const Eigen::Matrix3d R = T_target_source.linear();
  J.leftCols<3>() = R * hat(p_source);
  J.rightCols<3>() = -R;
  return J;
}

inline double plane_residual(const Eigen::Isometry3d& T_target_source, const Eigen::Vector3d& p_source,
                             const Eigen::Vector3d& q_target, const Eigen::Vector3d& n_target) {
  return n_target.dot(point_residual(T_target_source, p_source, q_target));
}

inline Eigen::Matrix<double, 1, 6> plane_jacobian(const Eigen::Isometry3d& T_target_source,
                                                  const Eigen::Vector3d& p_source, const Eigen::Vector3d& n_target) {
  return n_target.transpose() * point_jacobian(T_target_source, p_source);
}

// GICP's information matrix of a correspondence at rotation R.
inline Eigen::Matrix3d gicp_information(const Eigen::Matrix3d& R_target_source, const Eigen::Matrix3d& C_source,
                                        const Eigen::Matrix3d& C_target) {
  return (C_target + R_target_source * C_source * R_target_source.transpose()).inverse();
}

}  // namespace granary::registration
