#include "granary/core/so3.hpp"

#include <cmath>

namespace granary::core {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& w) {
  const double t2 = w.squaredNorm();
  double a, b;  // (1 - cos t) / t^2 and (t - sin t) / t^3
  if (t2 < 1e-6) {
    // Their series below 1e-3 rad: the closed forms lose digits to cancellation there.
    a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    const double t = std::sqrt(t2);
    const double h = std::sin(0.5 * t);
    a = 2.0 * h * h / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d W = hat(w);
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

}  // namespace granary::core
