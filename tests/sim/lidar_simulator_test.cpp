#include "granary/sim/lidar_simulator.hpp"
#include "granary/core/cloud_file.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "../temp_path.hpp"
#include "granary/core/pose.hpp"
#include "granary/scenes/warehouse.hpp"
#include "granary/sim/lidar_catalogue.hpp"

namespace granary::sim {
namespace {

class LidarSimulatorTest : public ::testing::Test {
 protected:
  scenes::WarehouseParams params;
  scenes::Scene scene = scenes::make_warehouse(params);
  RayCaster caster{scene};

  ScanRequest vlp16_at_centre(double sigma_m) const {
    ScanRequest r;
    r.model = (*lidar_model_by_name("vlp16"));
    r.model.physics.range_noise_sigma_m = sigma_m;
    r.T_world_sensor = core::make_pose({0.0, -4.0, 2.0}, {0.0, 0.0, 0.3});
    r.noise_seed = 7;
    return r;
  }
};

TEST_F(LidarSimulatorTest, OneVlp16RevolutionWithoutDropoutReturnsEveryBeam) {
  ScanRequest request = vlp16_at_centre(0.015);
  request.model.physics.dropout = false;
  const core::Scan scan = simulate_scan(caster, scene, request);
  EXPECT_EQ(scan.size(), 16u * 1800u);  // a closed hall, every surface inside the range limit
  std::vector<int> per_ring(16, 0);
  for (const auto& p : scan) ++per_ring[p.ring];
  for (int r = 0; r < 16; ++r) EXPECT_EQ(per_ring[r], 1800) << "ring " << r;
}

TEST_F(LidarSimulatorTest, NoiseFreePointsLieOnTheirTruePlanes) {
  const ScanRequest request = vlp16_at_centre(0.0);
  const core::Scan scan = simulate_scan(caster, scene, request);
  std::size_t on_planes = 0;
  for (const auto& p : scan) {
    if (p.plane_id < 0) continue;
    ++on_planes;
    const Eigen::Vector3d world = request.T_world_sensor * Eigen::Vector3d(p.x, p.y, p.z);
    ASSERT_LT(std::abs(scene.planes()[p.plane_id].signed_distance(world)), 2e-3) << "plane " << p.plane_id;
  }
  EXPECT_GT(on_planes, scan.size() * 9 / 10);
}

TEST_F(LidarSimulatorTest, RingElevationsAreRecoveredFromThePoints) {
  const core::Scan scan = simulate_scan(caster, scene, vlp16_at_centre(0.0));
  const double expected_deg[16] = {-15, -13, -11, -9, -7, -5, -3, -1, 1, 3, 5, 7, 9, 11, 13, 15};
  for (const auto& p : scan) {
    const double e = core::rad_to_deg(std::atan2(p.z, std::hypot(p.x, p.y)));
    ASSERT_NEAR(e, expected_deg[p.ring], 0.01);
  }
}

TEST_F(LidarSimulatorTest, RangeNoiseHasTheConfiguredSigma) {
  const double sigma = 0.03;
  ScanRequest request = vlp16_at_centre(sigma);
  const core::Scan noisy = simulate_scan(caster, scene, request);
  request.model.physics.range_noise_sigma_m = 0.0;
  const core::Scan exact = simulate_scan(caster, scene, request);
  ASSERT_EQ(noisy.size(), exact.size());  // all beams hit, far inside the range limits
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const double dr = noisy[i].getVector3fMap().norm() - exact[i].getVector3fMap().norm();
    sum += dr;
    sum_sq += dr * dr;
  }
  const double n = static_cast<double>(noisy.size());
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), sigma, 0.03 * sigma);
}

TEST_F(LidarSimulatorTest, SameSeedSameScanWhateverTheThreadCount) {
  const ScanRequest request = vlp16_at_centre(0.02);
  core::Scan one;
  core::Scan two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = simulate_scan(caster, scene, request);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = simulate_scan(caster, scene, request);
  }
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].getVector3fMap(), two[i].getVector3fMap());
    ASSERT_EQ(one[i].plane_id, two[i].plane_id);
  }
  ScanRequest other = request;
  other.noise_seed = 8;
  const core::Scan three = simulate_scan(caster, scene, other);
  EXPECT_NE(three[0].getVector3fMap(), one[0].getVector3fMap());
}

// Eight threads on this 2-core machine finish blocks far out of order, so many wait in their
// own slots to be moved into place: the scan must still be the one-thread scan, point for point
// (the fast single-echo path and the general echo path, whose blocks hold two echoes a beam).
TEST_F(LidarSimulatorTest, BlocksFinishedOutOfOrderStillMakeTheOneThreadScan) {
  for (const bool general : {false, true}) {
    ScanRequest request = vlp16_at_centre(0.02);
    request.model = *lidar_model_by_name("os1_128");  // 120 blocks of 2048 beams, then 32 of 512
    if (general) {
      request.model.physics.dust_rate_per_m = 0.01;
      request.model.physics.max_returns = 2;
    }
    core::Scan one;
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = simulate_scan(caster, scene, request);
    }
    ASSERT_GT(one.size(), 200000u);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 8);
    tbb::task_arena arena(8);
    for (int round = 0; round < 3; ++round) {
      core::Scan many;
      arena.execute([&] { many = simulate_scan(caster, scene, request); });
      ASSERT_EQ(many.size(), one.size()) << "general " << general << ", round " << round;
      for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(std::memcmp(&many[i], &one[i], sizeof(core::LidarPoint)), 0)
            << "general " << general << ", round " << round << ", point " << i;
      }
    }
  }
}

// The AVX-512 paths (the packet physics, the Risley directions) against the portable ones: every
// field of every point, bit for bit, over sensors of each pattern and physics that exercise each
// branch (range-growing noise, the normal quantile's tail cells, heavy dropout near the range
// limit, the blind zone).
TEST_F(LidarSimulatorTest, TheAvx512AndPortablePathsGiveTheSameCloud) {
  // The dispatch follows the CPU: on one without AVX-512 the comparison below runs the portable
  // path twice, and what it shows is that Simd::kAuto then falls back to it.
#if defined(__x86_64__)
  const bool cpu_has_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                              __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#else
  const bool cpu_has_avx512 = false;
#endif
  ASSERT_EQ(avx512_available(), cpu_has_avx512);
  struct Variant {
    const char* name;
    void (*apply)(LidarPhysics&);
  };
  const Variant variants[] = {
      {"catalogue physics", [](LidarPhysics&) {}},
      {"noise growing with range, 0.3 m",
       [](LidarPhysics& p) { p.range_noise_sigma_m = 0.3, p.range_noise_per_m = 0.01; }},
      {"20 m reach: most returns at risk of dropout", [](LidarPhysics& p) { p.max_range_m = 20.0; }},
      {"4 m blind zone, no noise", [](LidarPhysics& p) { p.min_range_m = 4.0, p.range_noise_sigma_m = 0.0; }},
      {"no dropout", [](LidarPhysics& p) { p.dropout = false; }},
  };
  std::size_t points = 0;
  for (const char* model : {"vlp16", "os1_128", "livox_avia", "livox_mid70"}) {
    for (const Variant& v : variants) {
      ScanRequest request = vlp16_at_centre(0.0);
      request.model = *lidar_model_by_name(model);
      v.apply(request.model.physics);
      const core::Scan vector = simulate_scan(caster, scene, request);
      request.simd = Simd::kScalar;
      const core::Scan scalar = simulate_scan(caster, scene, request);
      ASSERT_EQ(vector.size(), scalar.size()) << model << ", " << v.name;
      ASSERT_GT(vector.size(), 1000u) << model << ", " << v.name;
      for (std::size_t i = 0; i < vector.size(); ++i) {
        // The whole 32-byte point, padding included: both paths write it as zero.
        ASSERT_EQ(std::memcmp(&vector[i], &scalar[i], sizeof(core::LidarPoint)), 0)
            << model << ", " << v.name << ": point " << i << " at " << vector[i].getVector3fMap().transpose() << " vs "
            << scalar[i].getVector3fMap().transpose();
      }
      points += vector.size();
    }
  }
  EXPECT_GT(points, 1000000u);
}

TEST_F(LidarSimulatorTest, PointsCarryTheTruthOfTheFaceHit) {
  const core::Scan scan = simulate_scan(caster, scene, vlp16_at_centre(0.0));
  std::set<int> labels;
  for (const auto& p : scan) labels.insert(p.label);
  for (auto c : {scenes::SemanticClass::kGrain, scenes::SemanticClass::kWall, scenes::SemanticClass::kRoof,
                 scenes::SemanticClass::kColumn, scenes::SemanticClass::kEquipment}) {
    EXPECT_EQ(labels.count(static_cast<int>(c)), 1u) << scenes::to_string(c);
  }
}

TEST_F(LidarSimulatorTest, SensorOutsideTheHallSeesOnlyTheHall) {
  ScanRequest request = vlp16_at_centre(0.0);
  request.T_world_sensor = core::make_pose({0.0, 0.0, 200.0}, {0.0, 0.0, 0.0});  // far above
  EXPECT_EQ(simulate_scan(caster, scene, request).size(), 0u);
}

TEST_F(LidarSimulatorTest, PcdRoundTripKeepsEveryField) {
  const core::Scan scan = simulate_scan(caster, scene, vlp16_at_centre(0.02));
  const std::string path = granary::testing::unique_temp_path("granary_scan", ".pcd").string();
  core::write_scan_pcd(path, scan);
  const core::Scan back = core::read_scan_pcd(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.size(), scan.size());
  for (std::size_t i = 0; i < scan.size(); i += 101) {
    EXPECT_EQ(back[i].getVector3fMap(), scan[i].getVector3fMap());
    EXPECT_EQ(back[i].ring, scan[i].ring);
    EXPECT_EQ(back[i].time, scan[i].time);
    EXPECT_EQ(back[i].label, scan[i].label);
    EXPECT_EQ(back[i].plane_id, scan[i].plane_id);
    EXPECT_EQ(back[i].intensity, scan[i].intensity);
  }
}

}  // namespace
}  // namespace granary::sim
