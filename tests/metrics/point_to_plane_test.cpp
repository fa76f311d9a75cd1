#include "granary/metrics/point_to_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace granary::metrics {
namespace {

using registration::Cloud;
using registration::Point;

Cloud grid(float z, float step, int n) {
  Cloud c;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c.push_back(Point(step * i, step * j, z));
  }
  return c;
}

TEST(PointToPlaneTest, ParallelPlanesAtAKnownOffsetGiveThatDistance) {
  const Cloud target = grid(0.0f, 0.05f, 60);
  Cloud source;
  for (int i = 5; i < 55; i += 3) {
    for (int j = 5; j < 55; j += 3) source.push_back(Point(0.05f * i + 0.01f, 0.05f * j + 0.02f, 0.07f));
  }
  const PointToPlaneError e = point_to_plane_error(source, target, {});
  EXPECT_EQ(e.scored_points, source.size());
  EXPECT_NEAR(e.mean_m, 0.07, 1e-6);
}

TEST(PointToPlaneTest, TiltedTargetPlaneIsFitted) {
  // Target on the plane z = 0.5 x; a source point on its normal at distance 0.1.
  Cloud target;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) target.push_back(Point(0.05f * i, 0.05f * j, 0.025f * i));
  }
  const Eigen::Vector3f n = Eigen::Vector3f(-0.5f, 0.0f, 1.0f).normalized();
  const Eigen::Vector3f on_plane(1.0f, 1.0f, 0.5f);
  Cloud source;
  Point p;
  p.getVector3fMap() = on_plane + 0.1f * n;
  source.push_back(p);
  EXPECT_NEAR(point_to_plane_error(source, target, {}).mean_m, 0.1, 1e-5);
}

TEST(PointToPlaneTest, PointsOutsideTheOverlapAreNotScored) {
  const Cloud target = grid(0.0f, 0.05f, 40);
  Cloud source;
  source.push_back(Point(1.0f, 1.0f, 0.01f));
  source.push_back(Point(1.0f, 1.0f, 5.0f));  // 5 m above: beyond max_neighbor_distance_m
  const PointToPlaneError e = point_to_plane_error(source, target, {});
  EXPECT_EQ(e.scored_points, 1u);
  EXPECT_EQ(e.source_points, 2u);
  EXPECT_NEAR(e.mean_m, 0.01, 1e-6);
}

TEST(PointToPlaneTest, NeighboursOnALineGiveNoPlane) {
  Cloud line;  // one scan ring: collinear points
  for (int i = 0; i < 100; ++i) line.push_back(Point(0.02f * i, 0.0f, 0.0f));
  Cloud source;
  source.push_back(Point(1.0f, 0.0f, 0.3f));
  const PointToPlaneError e = point_to_plane_error(source, line, {});
  EXPECT_EQ(e.scored_points, 0u);
  EXPECT_EQ(e.not_planar_points, 1u);
  EXPECT_TRUE(std::isnan(e.mean_m));
  EXPECT_TRUE(std::isnan(e.median_m));
  EXPECT_TRUE(std::isnan(e.rmse_m));
}

TEST(PointToPlaneTest, MedianAndRmseOfKnownDistances) {
  // Four source points at 0.01, 0.02, 0.03 and 0.10 m above a flat target.
  const Cloud target = grid(0.0f, 0.05f, 60);
  Cloud source;
  const float heights[] = {0.01f, 0.02f, 0.03f, 0.10f};
  for (int i = 0; i < 4; ++i) source.push_back(Point(0.5f + 0.5f * i, 1.0f, heights[i]));
  const PointToPlaneError e = point_to_plane_error(source, target, {});
  ASSERT_EQ(e.scored_points, 4u);
  EXPECT_NEAR(e.mean_m, 0.04, 1e-6);
  EXPECT_NEAR(e.median_m, 0.025, 1e-6);
  EXPECT_NEAR(e.rmse_m, std::sqrt((1e-4 + 4e-4 + 9e-4 + 1e-2) / 4.0), 1e-6);
}

// A pair scored both ways round: a source plane tilted over a flat target, each cloud sampled
// finely (its surface) and coarsely (its points, as after the voxel grid).
struct TiltedPair {
  Cloud source_surface, source_points, target_surface, target_points;
  TiltedPair() {
    auto source_z = [](float x) { return 0.07f + 0.02f * x; };
    for (int i = 0; i < 60; ++i) {
      for (int j = 0; j < 60; ++j) {
        const float x = 0.05f * i, y = 0.05f * j;
        source_surface.push_back(Point(x, y, source_z(x)));
        target_surface.push_back(Point(x, y, 0.0f));
        if (i % 6 == 3 && j % 6 == 3) {
          source_points.push_back(Point(x, y, source_z(x)));
          target_points.push_back(Point(x, y, 0.0f));
        }
      }
    }
  }
};

TEST(SymmetricPointToPlaneTest, EachDirectionIsThePlainErrorAndTheirAverageIsReported) {
  const TiltedPair p;
  const auto e =
      symmetric_point_to_plane_error(p.source_points, p.source_surface, p.target_points, p.target_surface, {});
  const PointToPlaneError forward = point_to_plane_error(p.source_points, p.target_surface, {});
  const PointToPlaneError reverse = point_to_plane_error(p.target_points, p.source_surface, {});
  EXPECT_EQ(e.source_to_target.mean_m, forward.mean_m);
  EXPECT_EQ(e.target_to_source.mean_m, reverse.mean_m);
  // Source points stand at their height above z = 0; target points lie a factor cos(tilt) nearer
  // the tilted plane: the directions differ.
  EXPECT_NEAR(forward.mean_m, 0.07 + 0.02 * 1.5, 2e-3);
  EXPECT_NEAR(reverse.mean_m, forward.mean_m / std::sqrt(1.0 + 0.02 * 0.02), 2e-3);
  EXPECT_NEAR(e.symmetric.mean_m, 0.5 * (forward.mean_m + reverse.mean_m), 1e-12);
  EXPECT_NEAR(e.symmetric.rmse_m, std::sqrt(0.5 * (forward.rmse_m * forward.rmse_m + reverse.rmse_m * reverse.rmse_m)),
              1e-12);
  EXPECT_EQ(e.symmetric.scored_points, forward.scored_points + reverse.scored_points);
}

TEST(SymmetricPointToPlaneTest, SwappingSourceAndTargetGivesTheSameError) {
  const TiltedPair p;
  const auto a =
      symmetric_point_to_plane_error(p.source_points, p.source_surface, p.target_points, p.target_surface, {});
  const auto b =
      symmetric_point_to_plane_error(p.target_points, p.target_surface, p.source_points, p.source_surface, {});
  EXPECT_DOUBLE_EQ(a.symmetric.mean_m, b.symmetric.mean_m);
  EXPECT_DOUBLE_EQ(a.symmetric.median_m, b.symmetric.median_m);
  EXPECT_EQ(a.source_to_target.mean_m, b.target_to_source.mean_m);
}

TEST(SymmetricPointToPlaneTest, ADirectionThatScoresNothingMakesTheErrorUndefined) {
  const TiltedPair p;
  Cloud line;  // a surface with no plane: one scan ring
  for (int i = 0; i < 100; ++i) line.push_back(Point(0.02f * i, 1.0f, 0.05f));
  const auto e = symmetric_point_to_plane_error(p.source_points, line, p.target_points, p.target_surface, {});
  EXPECT_TRUE(std::isfinite(e.source_to_target.mean_m));
  EXPECT_EQ(e.target_to_source.scored_points, 0u);
  EXPECT_TRUE(std::isnan(e.symmetric.mean_m));
  EXPECT_TRUE(std::isnan(e.symmetric.rmse_m));
}

}  // namespace
}  // namespace granary::metrics
