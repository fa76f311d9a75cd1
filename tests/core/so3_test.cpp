#include "granary/core/so3.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace granary::core {
namespace {

Eigen::Matrix3d exp_of(const Eigen::Vector3d& w) {
  const double t = w.norm();
  return t > 0.0 ? Eigen::AngleAxisd(t, w / t).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

TEST(So3, HatIsTheCrossProduct) {
  const Eigen::Vector3d w(0.3, -1.2, 2.0), x(-0.7, 0.4, 1.1);
  EXPECT_LT((hat(w) * x - w.cross(x)).norm(), 1e-15);
}

// d(exp(w) x)/dw = -hat(exp(w) x) J_l(w), by central differences, on both sides of the series'
// switch at 1e-3 rad and far from it.
TEST(So3, TheLeftJacobianGivesTheDerivativeOfARotatedPoint) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.4, -0.5, 0.77).normalized();
  const Eigen::Vector3d x(1.3, -0.2, 0.9);
  for (const double angle : {0.0, 1e-4, 9.9e-4, 1.01e-3, 0.2, 1.4, 3.0}) {
    const Eigen::Vector3d w = angle * axis;
    const Eigen::Matrix3d analytic = -hat(exp_of(w) * x) * so3_left_jacobian(w);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
      const Eigen::Vector3d numeric = (exp_of(w + e) * x - exp_of(w - e) * x) / (2.0 * h);
      EXPECT_LT((analytic.col(k) - numeric).norm(), 1e-8) << "angle " << angle << " column " << k;
    }
  }
}

TEST(So3, TheSeriesAndTheClosedFormMeetAtTheSwitch) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const Eigen::Matrix3d below = so3_left_jacobian(1e-3 * (1.0 - 1e-15) * axis);
  const Eigen::Matrix3d above = so3_left_jacobian(1e-3 * (1.0 + 1e-15) * axis);
  EXPECT_LT((below - above).norm(), 1e-14);
}

}  // namespace
}  // namespace granary::core
