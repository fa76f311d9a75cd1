#include "granary/metrics/map_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granary/core/random.hpp"
#include "granary/core/units.hpp"

namespace granary::metrics {
namespace {

using registration::Cloud;
using registration::Point;

Cloud gaussian_blob(double sigma, int n, std::uint64_t seed) {
  Cloud c;
  for (int i = 0; i < n; ++i) {
    c.push_back(Point(sigma * core::standard_normal(seed, 3 * i), sigma * core::standard_normal(seed, 3 * i + 1),
                      sigma * core::standard_normal(seed, 3 * i + 2)));
  }
  return c;
}

// With a radius far beyond the blob every neighbourhood is the whole blob, whose entropy has the
// closed form 3/2 ln(2 pi e sigma^2); no downsampling, so the blob's density is untouched.
TEST(MapQualityTest, MmeOfAnIsotropicGaussianBlobMatchesTheClosedForm) {
  MapQualitySettings settings;
  settings.radius_m = 5.0;
  settings.voxel_leaf_m = 0.0;
  settings.max_query_points = 100;
  for (double sigma : {0.1, 0.2}) {
    const MapQuality q = map_quality(gaussian_blob(sigma, 10000, core::stream_id("blob")), settings);
    EXPECT_EQ(q.scored_points, 100u);
    EXPECT_NEAR(q.mean_map_entropy, 1.5 * std::log(2 * core::kPi * std::exp(1.0) * sigma * sigma), 0.04) << sigma;
    EXPECT_NEAR(q.mean_plane_variance_m2 / (sigma * sigma), 1.0, 0.1) << sigma;
  }
}

TEST(MapQualityTest, MpvOfANoisyPlaneIsItsNoiseVariance) {
  const double noise = 0.01;
  Cloud plane;
  const std::uint64_t seed = core::stream_id("plane");
  int draw = 0;
  for (int i = 0; i < 150; ++i) {
    for (int j = 0; j < 150; ++j)
      plane.push_back(Point(0.02 * i, 0.02 * j, noise * core::standard_normal(seed, draw++)));
  }
  MapQualitySettings settings;
  settings.voxel_leaf_m = 0.0;
  settings.max_query_points = 500;
  const MapQuality q = map_quality(plane, settings);
  EXPECT_GT(q.scored_points, 400u);
  EXPECT_NEAR(q.mean_plane_variance_m2 / (noise * noise), 1.0, 0.1);
}

TEST(MapQualityTest, ASecondMisalignedCopyRaisesBothMetrics) {
  // The same noisy floor twice: aligned, then the copy 10 cm higher (a misregistered sensor).
  Cloud a;
  const std::uint64_t seed = core::stream_id("floor");
  int draw = 0;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) a.push_back(Point(0.05 * i, 0.05 * j, 0.005 * core::standard_normal(seed, draw++)));
  }
  Cloud aligned = a;
  Cloud misaligned = a;
  for (const auto& p : a) {
    aligned.push_back(Point(p.x + 0.025f, p.y + 0.025f, p.z));
    misaligned.push_back(Point(p.x + 0.025f, p.y + 0.025f, p.z + 0.1f));
  }
  MapQualitySettings settings;
  settings.voxel_leaf_m = 0.0;
  settings.max_query_points = 2000;
  const MapQuality good = map_quality(aligned, settings);
  const MapQuality bad = map_quality(misaligned, settings);
  EXPECT_LT(good.mean_map_entropy + 0.5, bad.mean_map_entropy);
  EXPECT_LT(good.mean_plane_variance_m2 * 10, bad.mean_plane_variance_m2);
}

TEST(MapQualityTest, AnEmptyMapIsNotANumber) {
  const MapQuality q = map_quality(Cloud(), {});
  EXPECT_EQ(q.scored_points, 0u);
  EXPECT_TRUE(std::isnan(q.mean_map_entropy));
}

}  // namespace
}  // namespace granary::metrics
