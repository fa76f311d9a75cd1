// SE(3) for the native registration engine. The tangent order is rotation first,
// delta = [omega; v] (as small_gicp), and perturbations act on the right: T * exp(delta).
#pragma once

#include <Eigen/Geometry>

#include "granary/core/so3.hpp"

namespace granary::registration {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

using core::hat;  // the cross-product matrix

// exp of a rotation vector (radians).
Eigen::Matrix3d so3_exp(const Eigen::Vector3d& omega_rad);

// exp of a tangent vector [omega_rad; v_m], rotation first.
Eigen::Isometry3d se3_exp(const Vector6d& delta);

}  // namespace granary::registration
