// The physics of simulated returns against their analytic expectations: range noise, dropout
// towards grazing incidence, divergence sub-rays at edges, dust, thread-count independence.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>

#include "granary/core/pose.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "granary/sim/lidar_simulator.hpp"
#include "test_scenes.hpp"

namespace granary::sim {
namespace {

using testing::add_quad;
using testing::box_room;

// A table-pattern model of beams on a grid of angles around +x (half width in radians).
LidarModel cone_model(double half_rad, int side) {
  LidarModel m;
  m.name = "cone";
  m.pattern = ScanPattern::kTable;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      const double a = half_rad * (2.0 * i / (side - 1) - 1.0);
      const double e = half_rad * (2.0 * j / (side - 1) - 1.0);
      m.table.directions.push_back(
          Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)).cast<float>());
      m.table.time_s.push_back(0.0f);
      m.table.rings.push_back(0);
    }
  }
  m.physics.range_noise_sigma_m = 0.0;
  return m;
}

core::Scan simulate(const scenes::Scene& scene, const ScanRequest& request) {
  const RayCaster caster(scene);
  return simulate_scan(caster, scene, request);
}

TEST(LidarPhysicsTest, RangeNoiseOfOneHundredThousandWallReturnsHasTheConfiguredSigma) {
  const scenes::Scene room = box_room(10.0);
  const RayCaster caster(room);
  ScanRequest request;
  request.model = *lidar_model_by_name("os1_128");
  request.model.spinning.columns = 1024;  // 131,072 beams, every one on a wall of the room
  request.T_world_sensor = core::make_pose({1.0, -2.0, 0.5}, {0.0, 0.0, 0.4});
  request.noise_seed = 3;
  for (const double per_m : {0.0, 0.002}) {
    request.model.physics.range_noise_sigma_m = 0.02;
    request.model.physics.range_noise_per_m = per_m;
    const core::Scan noisy = simulate_scan(caster, room, request);
    ScanRequest exact_request = request;
    exact_request.model.physics.range_noise_sigma_m = 0.0;
    exact_request.model.physics.range_noise_per_m = 0.0;
    const core::Scan exact = simulate_scan(caster, room, exact_request);
    ASSERT_EQ(noisy.size(), exact.size());
    ASSERT_GT(noisy.size(), 100000u);
    double sum = 0, sum_sq = 0;
    for (std::size_t i = 0; i < noisy.size(); ++i) {
      const double r = exact[i].getVector3fMap().norm();
      const double z = (noisy[i].getVector3fMap().norm() - r) / (0.02 + per_m * r);  // in units of sigma(r)
      sum += z;
      sum_sq += z * z;
    }
    const double n = static_cast<double>(noisy.size());
    EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n)) << per_m;
    EXPECT_NEAR(std::sqrt(sum_sq / n - (sum / n) * (sum / n)), 1.0, 0.03) << per_m;
  }
}

TEST(LidarPhysicsTest, DropoutRisesTowardsGrazingIncidenceAsTheLinkBudgetSays) {
  ScanRequest request;
  request.model = cone_model(core::deg_to_rad(0.1), 50);  // 2,500 beams, all at about 60 m
  request.model.physics.max_range_m = 100.0;
  request.model.physics.max_range_reflectivity = 0.1;
  request.noise_seed = 5;
  const double d = 60.0;
  const double rho = request.model.physics.reflectivity[static_cast<int>(scenes::SemanticClass::kWall)];
  double previous = -1.0;
  for (const double incidence_deg : {0.0, 30.0, 60.0, 75.0, 80.0, 85.0}) {
    const double th = core::deg_to_rad(incidence_deg);
    scenes::Scene scene;  // a wall through (d, 0, 0) whose normal is `incidence` off the beams
    add_quad(scene, {d, 0, 0}, {std::sin(th), std::cos(th), 0}, {0, 0, 1}, 400, 50);
    const core::Scan scan = simulate(scene, request);
    const double lost = 1.0 - static_cast<double>(scan.size()) / 2500.0;
    // P(loss) = 0.5^((r_max / r)^2), r_max^2 = max_range^2 rho cos(incidence) / reference.
    const double margin = 100.0 * 100.0 * rho * std::cos(th) / 0.1 / (d * d);
    EXPECT_NEAR(lost, std::exp2(-margin), 0.035) << incidence_deg << " deg";
    EXPECT_GE(lost, previous) << incidence_deg << " deg";
    previous = lost;
  }
  EXPECT_GT(previous, 0.25);
  request.model.physics.dropout = false;  // switched off: every beam returns
  scenes::Scene scene;
  add_quad(scene, {d, 0, 0}, {std::sin(1.4), std::cos(1.4), 0}, {0, 0, 1}, 400, 50);
  EXPECT_EQ(simulate(scene, request).size(), 2500u);
}

class DivergenceTest : public ::testing::Test {
 protected:
  // A far wall at x = 20 and, in front of it, a near panel at x = 10 covering y < 0: the beams
  // sweep across the panel's edge.
  scenes::Scene scene = [] {
    scenes::Scene s;
    add_quad(s, {20, 0, 0}, {0, 1, 0}, {0, 0, 1}, 50, 50);
    add_quad(s, {10, -5, 0}, {0, 1, 0}, {0, 0, 1}, 5, 5, scenes::SemanticClass::kEquipment);
    return s;
  }();
  ScanRequest request = [] {
    ScanRequest r;
    r.model = cone_model(core::deg_to_rad(2.0), 41);
    r.model.physics.dropout = false;
    r.model.physics.beam_divergence_rad = core::deg_to_rad(0.5);
    r.model.physics.divergence_subrays = 7;
    return r;
  }();
  int mixed(const core::Scan& scan) const {
    int n = 0;
    for (const auto& p : scan) {
      const double r = p.getVector3fMap().norm();
      const double x = p.x;
      n += (x > 10.05 && x < 19.95 && r > 0) ? 1 : 0;
    }
    return n;
  }
};

TEST_F(DivergenceTest, MeanRuleGivesMixedEdgePointsStrongestDoesNot) {
  request.model.physics.return_rule = ReturnRule::kMean;
  const core::Scan mean = simulate(scene, request);
  EXPECT_EQ(mean.size(), 41u * 41u);
  EXPECT_GT(mixed(mean), 0);
  request.model.physics.return_rule = ReturnRule::kStrongest;
  EXPECT_EQ(mixed(simulate(scene, request)), 0);
  request.model.physics.return_rule = ReturnRule::kFirst;
  EXPECT_EQ(mixed(simulate(scene, request)), 0);
  request.model.physics.beam_divergence_rad = 0.0;  // off: one ray per beam, no mixing
  request.model.physics.return_rule = ReturnRule::kMean;
  EXPECT_EQ(mixed(simulate(scene, request)), 0);
}

TEST_F(DivergenceTest, DualReturnKeepsBothEchoesOfAnEdge) {
  request.model.physics.return_rule = ReturnRule::kFirst;
  const core::Scan single = simulate(scene, request);
  request.model.physics.max_returns = 2;
  const core::Scan dual = simulate(scene, request);
  EXPECT_EQ(single.size(), 41u * 41u);
  EXPECT_GT(dual.size(), single.size());  // the beams straddling the edge return twice
  EXPECT_EQ(mixed(dual), 0);
}

TEST(LidarPhysicsTest, DustReturnsFollowTheRatePerMetre) {
  const scenes::Scene room = box_room(10.0);
  const RayCaster caster(room);
  ScanRequest request;
  request.model = *lidar_model_by_name("vlp16");  // dual return: dust first, the wall last
  request.model.physics.range_noise_sigma_m = 0.0;
  request.model.physics.dropout = false;
  request.noise_seed = 9;
  const core::Scan clean = simulate_scan(caster, room, request);
  ASSERT_EQ(clean.size(), 28800u);
  const double rate = 0.01;
  double expected = 0.0;
  for (const auto& p : clean) {
    expected += -std::expm1(-rate * (p.getVector3fMap().norm() - request.model.physics.min_range_m));
  }
  request.model.physics.dust_rate_per_m = rate;
  const core::Scan dusty = simulate_scan(caster, room, request);
  std::size_t dust = 0;
  for (const auto& p : dusty) {
    if (p.label != kDustLabel) continue;
    ++dust;
    EXPECT_LT(p.getVector3fMap().norm(), 10.0 * std::sqrt(3.0));
    EXPECT_EQ(p.plane_id, -1);
  }
  EXPECT_NEAR(static_cast<double>(dust), expected, 4.0 * std::sqrt(expected));
  EXPECT_EQ(dusty.size() - dust, 28800u);  // every wall echo kept as the last return
  request.model.physics.max_returns = 1;   // single return: dust hides the wall
  EXPECT_EQ(simulate_scan(caster, room, request).size(), 28800u);
}

void expect_identical(const core::Scan& a, const core::Scan& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::memcmp(&a[i].x, &b[i].x, sizeof(float) * 3), 0) << i;
    ASSERT_EQ(a[i].intensity, b[i].intensity) << i;
    ASSERT_EQ(a[i].ring, b[i].ring) << i;
    ASSERT_EQ(a[i].time, b[i].time) << i;
    ASSERT_EQ(a[i].label, b[i].label) << i;
    ASSERT_EQ(a[i].plane_id, b[i].plane_id) << i;
  }
}

TEST(LidarPhysicsTest, SingleEchoFastPathAgreesWithTheGeneralPath) {
  const scenes::Scene room = box_room(30.0);
  const RayCaster caster(room);
  ScanRequest request;
  request.model = *lidar_model_by_name("os1_64");
  request.model.physics.range_noise_per_m = 0.001;
  request.model.physics.max_returns = 1;
  request.T_world_sensor = core::make_pose({3.0, -1.0, 0.5}, {0.1, 0.0, 0.7});
  request.noise_seed = 17;
  const core::Scan fast = simulate_scan(caster, room, request);
  // A dust rate too small to ever fire sends every beam through the general echo path.
  request.model.physics.dust_rate_per_m = 1e-15;
  const core::Scan general = simulate_scan(caster, room, request);
  ASSERT_GT(fast.size(), 60000u);
  ASSERT_LT(fast.size(), 65536u);  // some beams dropped out at grazing incidence on the far walls
  expect_identical(fast, general);
}

TEST(LidarPhysicsTest, EveryEffectOnOneAndTwoThreadsGiveBitIdenticalClouds) {
  const scenes::Scene room = box_room(12.0);
  const RayCaster caster(room);
  // The OS1-128's frame is large enough for blocks of 8192 beams on two workers; one cuts 2048.
  for (const char* name : {"vlp16", "livox_avia", "livox_mid360", "os1_128"}) {
    ScanRequest request;
    request.model = *lidar_model_by_name(name);
    auto& p = request.model.physics;
    p.angular_jitter_sigma_rad = core::deg_to_rad(0.05);
    p.beam_divergence_rad = core::deg_to_rad(0.2);
    p.divergence_subrays = 5;
    p.return_rule = ReturnRule::kMean;
    p.dust_rate_per_m = 0.02;
    p.max_returns = 2;
    p.range_noise_per_m = 0.001;
    request.motion.velocity_mps = {1.0, 0.3, 0.0};
    request.motion.yaw_rate_radps = 0.5;
    request.T_world_sensor = core::make_pose({0.5, 0.2, 0.1}, {0.0, 0.1, 0.3});
    request.noise_seed = 21;
    core::Scan one, two;
    {
      // An arena of one: one worker, so the frame is cut into blocks as one thread cuts it.
      tbb::task_arena one_thread(1);
      one_thread.execute([&] { one = simulate_scan(caster, room, request); });
    }
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      tbb::task_arena two_threads(2);
      two_threads.execute([&] { two = simulate_scan(caster, room, request); });
    }
    ASSERT_GT(one.size(), 10000u) << name;
    expect_identical(one, two);
  }
}

}  // namespace
}  // namespace granary::sim
