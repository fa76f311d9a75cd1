// The covariance neighbourhood of a sparse ring: the k nearest of a ring point lie on its own
// ring, so their plane's normal follows the range noise; a neighbourhood grown until it spans
// the next ring finds the surface.
#include "granary/registration/point_covariances.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace granary::registration {
namespace {

// Two rings 0.3 m apart on the floor z = 0, a point every centimetre, each return displaced
// along its ray, which meets the floor at 10 degrees.
Points two_floor_rings() {
  std::mt19937 rng(7);
  std::normal_distribution<double> range_noise(0.0, 0.01);
  const double grazing = 10.0 * M_PI / 180.0;
  const Eigen::Vector3d ray(0.0, std::cos(grazing), -std::sin(grazing));
  Points points;
  for (double y : {0.0, 0.3}) {
    for (int i = 0; i < 200; ++i) points.push_back(Eigen::Vector3d(0.01 * i, y, 0.0) + range_noise(rng) * ray);
  }
  return points;
}

double tilt_deg(const Eigen::Vector3d& normal) {
  return std::acos(std::min(1.0, std::abs(normal.z()))) * 180.0 / M_PI;
}

TEST(PointCovariancesTest, OneRingsNeighboursTiltTheNormalTowardsTheRay) {
  const Points points = two_floor_rings();
  const KdTree tree(points);
  NativeSettings settings;  // the k nearest
  const SurfaceModel model = estimate_surfaces(points, tree, 20, settings);
  // Across its ring the neighbourhood is only as wide as the noise, which lies along the ray:
  // the normal is perpendicular to the ray, tilted from the floor's by the grazing angle.
  EXPECT_NEAR(tilt_deg(model.normals[100]), 10.0, 1.0);
}

TEST(PointCovariancesTest, ANeighbourhoodGrownAcrossRingsFindsTheFloor) {
  const Points points = two_floor_rings();
  const KdTree tree(points);
  NativeSettings settings;
  settings.neighbourhood = CovarianceNeighbourhood::kSpanning;
  settings.covariance_min_span_m = 0.05;
  const SurfaceModel model = estimate_surfaces(points, tree, 20, settings);
  EXPECT_LT(tilt_deg(model.normals[100]), 2.0);
  EXPECT_LT(tilt_deg(model.normals[300]), 2.0);
  // Capped: with at most 20 points the neighbourhood cannot reach the other ring.
  settings.covariance_max_k = 20;
  EXPECT_NEAR(tilt_deg(estimate_surfaces(points, tree, 20, settings).normals[100]), 10.0, 1.0);
}

TEST(PointCovariancesTest, SpanningSettingsAreValidatedByName) {
  NativeSettings s;
  s.covariance_min_span_m = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = NativeSettings{};
  s.covariance_max_k = 2;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace granary::registration
