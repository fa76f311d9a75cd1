#include "granary/metrics/planar_consistency.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "granary/core/random.hpp"
#include "granary/core/units.hpp"

namespace granary::metrics {
namespace {

using registration::Cloud;
using registration::Point;

// A noisy square patch of a plane: centre c, in-plane axes u and v, normal n, half-size h.
void add_patch(Cloud& cloud, const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v, double h,
               double step, double noise, std::uint64_t seed) {
  const Eigen::Vector3d n = u.cross(v).normalized();
  std::uint64_t draw = 0;
  const int cells = static_cast<int>(std::lround(2 * h / step));
  for (int i = 0; i <= cells; ++i) {
    for (int j = 0; j <= cells; ++j) {
      const double a = -h + i * step;
      const double b = -h + j * step;
      const Eigen::Vector3d p = c + a * u + b * v + noise * core::standard_normal(seed, draw++) * n;
      cloud.push_back(Point(p.x(), p.y(), p.z()));
    }
  }
}

TEST(PlanarConsistencyTest, FitPlaneRecoversAKnownPlane) {
  Cloud cloud;
  add_patch(cloud, {0, 0, 2.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 2.0, 0.1, 0.005, 1);
  const auto plane = fit_plane(cloud, {}, {});
  ASSERT_TRUE(plane.has_value());
  EXPECT_LT(normal_angle_rad(plane->normal, Eigen::Vector3d::UnitZ()), 0.005);
  EXPECT_NEAR(std::abs(plane->offset), 2.0, 0.005);
}

TEST(PlanarConsistencyTest, TooFewPointsIsNoPlane) {
  Cloud cloud;
  add_patch(cloud, {0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.2, 0.1, 0.0, 1);
  EXPECT_FALSE(fit_plane(cloud, {}, {}).has_value());  // 25 points < min_plane_points
}

// Two sensors see the same wall; the registered source is off by a known offset along the normal.
TEST(PlanarConsistencyTest, ParallelPlanesAtAKnownOffsetGiveThatDistance) {
  const double offset = 0.08;
  Cloud target;
  Cloud source;
  add_patch(target, {5.0, 0, 1.5}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.5, 0.05, 0.0, 1);
  add_patch(source, {5.0 + offset, 0.3, 1.4}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.2, 0.07, 0.0, 2);
  const auto planes = planar_consistency_ransac(source, target, {});
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_EQ(planes[0].label, "vertical");
  EXPECT_NEAR(planes[0].source_to_target_distance_m, offset, 1e-4);
  EXPECT_NEAR(planes[0].target_to_source_distance_m, offset, 1e-4);
  EXPECT_NEAR(planes[0].normal_angle_rad, 0.0, 1e-4);
}

TEST(PlanarConsistencyTest, APlaneRotatedByAKnownAngleGivesThatNormalError) {
  const double angle = 2.0 * core::kPi / 180.0;
  Cloud target;
  Cloud source;
  add_patch(target, {0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 3.0, 0.1, 0.0, 1);
  // The source's view of the floor, tilted by `angle` about an axis in the plane.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  add_patch(source, {0.2, -0.1, 0}, R * Eigen::Vector3d::UnitX(), R * Eigen::Vector3d::UnitY(), 2.0, 0.1, 0.0, 2);
  const auto planes = planar_consistency_ransac(source, target, {});
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_EQ(planes[0].label, "horizontal");
  EXPECT_NEAR(planes[0].normal_angle_rad, angle, 1e-5);
}

TEST(PlanarConsistencyTest, RansacSeparatesAWallFromTheFloorAndNamesThemByLabel) {
  Cloud target;
  Cloud source;
  add_patch(target, {0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 3.0, 0.1, 0.01, 1);
  const std::size_t floor_points = target.size();
  add_patch(target, {4.0, 0, 1.5}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.4, 0.1, 0.01, 2);
  add_patch(source, {0.1, 0.1, 0.02}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 2.5, 0.15, 0.01, 3);
  add_patch(source, {4.03, 0.1, 1.5}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.2, 0.15, 0.01, 4);
  std::vector<std::string> labels(target.size(), "wall");
  std::fill(labels.begin(), labels.begin() + floor_points, "grain");
  const auto planes = planar_consistency_ransac(source, target, {}, labels);
  ASSERT_EQ(planes.size(), 2u);
  for (const auto& p : planes) {
    const double expected = p.label == "grain" ? 0.02 : 0.03;
    EXPECT_NEAR(p.source_to_target_distance_m, expected, 0.006) << p.label;
    EXPECT_LT(p.normal_angle_rad, 1.0 * core::kPi / 180.0) << p.label;
  }
  EXPECT_NE(planes[0].label, planes[1].label);
}

TEST(PlanarConsistencyTest, TruthPlanesScoreEachFitAgainstTheTruth) {
  // Target exact on the wall x = 5; source 5 cm in front of it and tilted 1 degree.
  const double angle = 1.0 * core::kPi / 180.0;
  Cloud target;
  Cloud source;
  add_patch(target, {5.0, 0, 1.5}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.5, 0.05, 0.0, 1);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  add_patch(source, {4.95, 0, 1.5}, R * Eigen::Vector3d::UnitY(), R * Eigen::Vector3d::UnitZ(), 1.0, 0.05, 0.0, 2);
  const std::map<int, TruthPlane> truth = {{7, {Eigen::Vector3d(-1, 0, 0), 5.0, "wall"}}};
  const auto planes = planar_consistency_truth(source, std::vector<std::int32_t>(source.size(), 7), target,
                                               std::vector<std::int32_t>(target.size(), 7), truth, {});
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_EQ(planes[0].label, "wall");
  EXPECT_EQ(planes[0].truth_plane_id, 7);
  EXPECT_NEAR(planes[0].normal_angle_rad, angle, 1e-5);
  EXPECT_NEAR(planes[0].source_truth_angle_rad, angle, 1e-5);
  EXPECT_NEAR(planes[0].source_truth_offset_m, 0.05, 1e-4);  // at the source patch's centre
  EXPECT_NEAR(planes[0].target_truth_angle_rad, 0.0, 1e-5);
  EXPECT_NEAR(planes[0].target_truth_offset_m, 0.0, 1e-4);
}

TEST(PlanarConsistencyTest, NoSharedPlaneIsAnEmptyResult) {
  Cloud target;
  Cloud source;
  add_patch(target, {0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 2.0, 0.1, 0.0, 1);
  add_patch(source, {0, 0, 3.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 2.0, 0.1, 0.0, 2);
  EXPECT_TRUE(planar_consistency_ransac(source, target, {}).empty());  // 3 m apart: not the same surface
}

}  // namespace
}  // namespace granary::metrics
