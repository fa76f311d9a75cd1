#include "granary/photo/collinearity_jacobian.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "granary/photo/bundle_costs.hpp"

namespace granary::photo {
namespace {

// The analytic cost against the automatic derivatives of the templated projection (themselves
// checked against central differences in camera_test.cpp), at rotations of every size: zero,
// below the series' switch, about it, and large. At 1e-7 rad Ceres' closed form is the less
// exact one (1 - cos t in double keeps two digits there, and its derivative inherits that), so
// the tolerance there is 1e-6.
TEST(AnalyticCollinearity, ResidualsAndJacobiansMatchTheAutomaticOnes) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double angles[] = {0.0, 1e-7, 1e-4, 1e-3, 2e-3, 0.3, 1.5, 3.0};
  for (const double angle : angles) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      EopBlock eop{};
      for (int k = 0; k < 3; ++k) eop[k] = angle * axis[k];
      for (int k = 3; k < 6; ++k) eop[k] = 2.0 * unit(rng);
      const IopBlock iop{4650.0 + 10.0 * unit(rng), 12.0 * unit(rng), 8.0 * unit(rng), -0.08 + 0.01 * unit(rng),
                         0.03 * unit(rng), 0.01 * unit(rng), 2e-4 * unit(rng), 1e-4 * unit(rng)};
      // A point in front of the camera, within the frame's field: camera frame first.
      const Eigen::Vector3d in_camera(0.5 * unit(rng), 0.4 * unit(rng), 4.0 + unit(rng));
      Eigen::Matrix3d R_camera_world;
      ceres::AngleAxisToRotationMatrix(eop.data(), ceres::ColumnMajorAdapter3x3(R_camera_world.data()));
      const Eigen::Vector3d point = R_camera_world.transpose() * in_camera + Eigen::Vector3d(eop[3], eop[4], eop[5]);
      const Eigen::Vector2d observed(2592.0 + 100.0 * unit(rng), 1728.0 + 100.0 * unit(rng));

      std::unique_ptr<ceres::CostFunction> automatic(CollinearityCost::create(observed, 5184.0, 3456.0, 0.5));
      const AnalyticCollinearityCost analytic(observed, 5184.0, 3456.0, 0.5);
      const double* blocks[3] = {eop.data(), iop.data(), point.data()};
      double ra[2], rn[2], ja[3][2 * kIopSize], jn[3][2 * kIopSize];
      double* jac_a[3] = {ja[0], ja[1], ja[2]};
      double* jac_n[3] = {jn[0], jn[1], jn[2]};
      ASSERT_TRUE(automatic->Evaluate(blocks, ra, jac_a));
      ASSERT_TRUE(analytic.Evaluate(blocks, rn, jac_n));
      for (int k = 0; k < 2; ++k) EXPECT_NEAR(rn[k], ra[k], 1e-9 * (1.0 + std::abs(ra[k])));
      const int sizes[3] = {kEopSize, kIopSize, 3};
      for (int b = 0; b < 3; ++b) {
        for (int k = 0; k < 2 * sizes[b]; ++k) {
          const double tolerance = angle > 0.0 && angle < 1e-5 ? 1e-6 : 1e-8;
          EXPECT_NEAR(jn[b][k], ja[b][k], tolerance * (1.0 + std::abs(ja[b][k])))
              << "angle " << angle << " block " << b << " entry " << k;
        }
      }
      // Residuals alone, and one Jacobian block alone, give the same numbers.
      double r_only[2];
      ASSERT_TRUE(analytic.Evaluate(blocks, r_only, nullptr));
      EXPECT_EQ(r_only[0], rn[0]);
      double j_point[6];
      double* one[3] = {nullptr, nullptr, j_point};
      ASSERT_TRUE(analytic.Evaluate(blocks, r_only, one));
      for (int k = 0; k < 6; ++k) EXPECT_EQ(j_point[k], jn[2][k]);
    }
  }
}

TEST(AnalyticCollinearity, APointBehindTheCameraIsReported) {
  const EopBlock eop{};
  const IopBlock iop{4650.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double ahead[3] = {0.1, 0.2, 5.0}, behind[3] = {0.1, 0.2, -5.0};
  double px[2];
  EXPECT_TRUE(project_with_jacobians(eop.data(), iop.data(), ahead, 5184, 3456, px, nullptr, nullptr, nullptr));
  EXPECT_FALSE(project_with_jacobians(eop.data(), iop.data(), behind, 5184, 3456, px, nullptr, nullptr, nullptr));
}

}  // namespace
}  // namespace granary::photo
