// Rotation-vector calculus shared by the LiDAR registration and the imagery adjustment: the
// cross-product matrix and the left Jacobian of SO(3).
#pragma once

#include <Eigen/Core>

namespace granary::core {

// The cross-product matrix: hat(w) * x == w.cross(x).
Eigen::Matrix3d hat(const Eigen::Vector3d& w);

// The left Jacobian of SO(3) at the rotation vector w (radians): exp(w + dw) equals
// exp(J_l(w) dw) exp(w) to first order, so d(exp(w) x)/dw = -hat(exp(w) x) J_l(w); it is also
// the V of SE(3)'s exp, t = J_l(w) v.
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& w);

}  // namespace granary::core
