#include "granary/photo/camera.hpp"

#include <gtest/gtest.h>

#include "granary/photo/bundle_costs.hpp"

namespace granary::photo {
namespace {

Camera distorted_camera() {
  Camera c;
  c.x0_m = 10 * c.pixel_pitch_m;
  c.y0_m = -6 * c.pixel_pitch_m;
  c.k1 = -0.08;
  c.k2 = 0.03;
  c.k3 = 0.01;
  c.p1 = 2e-4;
  c.p2 = -1e-4;
  return c;
}

TEST(Camera, PointOnTheAxisLandsOnThePrincipalPoint) {
  const Camera c = distorted_camera();
  Eigen::Vector2d px;
  ASSERT_TRUE(project_point(c, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, 5), &px));
  EXPECT_NEAR(px.x(), 0.5 * c.width_px + 10.0, 1e-9);
  EXPECT_NEAR(px.y(), 0.5 * c.height_px - 6.0, 1e-9);
}

TEST(Camera, KnownPointWithoutDistortionFollowsCollinearity) {
  Camera c;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.translation() = Eigen::Vector3d(1, 2, 3);
  Eigen::Vector2d px;
  ASSERT_TRUE(project_point(c, T_world_camera, Eigen::Vector3d(1.5, 1.75, 8), &px));
  EXPECT_NEAR(px.x(), 0.5 * c.width_px + c.principal_distance_px() * 0.1, 1e-9);
  EXPECT_NEAR(px.y(), 0.5 * c.height_px - c.principal_distance_px() * 0.05, 1e-9);
  EXPECT_FALSE(project_point(c, T_world_camera, Eigen::Vector3d(1, 2, 1), &px));  // behind
}

TEST(Camera, PositiveK1MovesPointsOutwardAndPositiveP1MovesThemAlongX) {
  Camera plain, radial, decentred;
  radial.k1 = 0.1;
  decentred.p1 = 1e-3;
  const Eigen::Vector3d p(1.0, 0.5, 4.0);
  Eigen::Vector2d a, b, d;
  project_point(plain, Eigen::Isometry3d::Identity(), p, &a);
  project_point(radial, Eigen::Isometry3d::Identity(), p, &b);
  project_point(decentred, Eigen::Isometry3d::Identity(), p, &d);
  const Eigen::Vector2d centre(0.5 * plain.width_px, 0.5 * plain.height_px);
  EXPECT_GT((b - centre).norm(), (a - centre).norm() + 1.0);
  EXPECT_NEAR((b - centre).normalized().dot((a - centre).normalized()), 1.0, 1e-12);  // radially
  EXPECT_GT(d.x(), a.x());
}

TEST(Camera, PixelToRayToPixelRoundTrips) {
  const Camera c = distorted_camera();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_world_camera.translation() = Eigen::Vector3d(-1, 4, 2);
  for (const Eigen::Vector2d& pixel :
       {Eigen::Vector2d(100, 200), Eigen::Vector2d(2592, 1728), Eigen::Vector2d(5000, 3300)}) {
    const Eigen::Vector3d point = T_world_camera * (6.0 * ray_in_camera(c, pixel));
    Eigen::Vector2d back;
    ASSERT_TRUE(project_point(c, T_world_camera, point, &back));
    EXPECT_NEAR((back - pixel).norm(), 0.0, 1e-6);
  }
}

TEST(Camera, BlocksRoundTrip) {
  const Camera c = distorted_camera();
  const Camera back = camera_with(Camera{}, iop_block_of(c));
  EXPECT_NEAR(back.principal_distance_m, c.principal_distance_m, 1e-15);
  EXPECT_NEAR(back.x0_m, c.x0_m, 1e-15);
  EXPECT_EQ(back.k3, c.k3);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(3, -2, 1);
  EXPECT_TRUE(T_world_camera_of(eop_block_of(T)).isApprox(T, 1e-12));
}

TEST(Camera, AutomaticDerivativesMatchNumericOnes) {
  const Camera c = distorted_camera();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EopBlock eop = eop_block_of(T);
  IopBlock iop = iop_block_of(c);
  double point[3] = {0.7, -0.4, 5.0};
  const CollinearityCost cost{Eigen::Vector2d(3000, 1500), 5184.0, 3456.0, 0.5};
  std::unique_ptr<ceres::CostFunction> automatic(CollinearityCost::create(cost.observed, 5184.0, 3456.0, 0.5));
  auto* copy = new CollinearityCost(cost);
  ceres::NumericDiffCostFunction<CollinearityCost, ceres::CENTRAL, 2, kEopSize, kIopSize, 3> numeric(copy);
  const double* blocks[3] = {eop.data(), iop.data(), point};
  double ra[2], rn[2], ja[3][2 * kIopSize], jn[3][2 * kIopSize];
  double* jac_a[3] = {ja[0], ja[1], ja[2]};
  double* jac_n[3] = {jn[0], jn[1], jn[2]};
  ASSERT_TRUE(automatic->Evaluate(blocks, ra, jac_a));
  ASSERT_TRUE(numeric.Evaluate(blocks, rn, jac_n));
  const int sizes[3] = {kEopSize, kIopSize, 3};
  for (int b = 0; b < 3; ++b) {
    for (int k = 0; k < 2 * sizes[b]; ++k) EXPECT_NEAR(ja[b][k], jn[b][k], 1e-5 * (1.0 + std::abs(jn[b][k])));
  }
}

}  // namespace
}  // namespace granary::photo
