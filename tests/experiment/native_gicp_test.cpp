// gicp_native against PCL's GICP on the default experiment's two pairs (seed 1), from seeded
// starts up to 10 deg / 0.5 m off the truth.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cstdio>
#include <numeric>
#include <random>

#include "granary/core/pose.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

const ExperimentOutcome& outcome() {
  static const ExperimentOutcome o = [] {
    // The built-in experiments/default.yaml: both methods with the settings `granary run` uses.
    ExperimentConfig c = parse_experiment(default_experiment_yaml(), "<built-in default>");
    c.pipeline.methods = {Method::kGicp};
    c.primary_method = Method::kGicp;
    return run_experiment(c);
  }();
  return o;
}

// The truth of a pair's base-frame registration: source_base -> target_base.
Eigen::Isometry3d truth_of(const registration::PreparedPair& pair) {
  for (const ResultRow& row : outcome().rows) {
    if (row.registration.source != pair.source) continue;
    return outcome().sensor(pair.target).T_base_sensor_init * row.T_target_source_gt *
           outcome().sensor(pair.source).T_base_sensor_init.inverse();
  }
  throw std::runtime_error("no row for " + pair.source);
}

double rotation_deg(const Eigen::Isometry3d& E) { return core::rad_to_deg(core::rotation_angle(E.linear())); }

// A start `seed` draws: a rotation of up to 10 deg about a random axis, a shift of up to 0.5 m.
Eigen::Isometry3d perturbation(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
  const Eigen::Vector3d direction = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
  Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
  P.linear() = Eigen::AngleAxisd(core::deg_to_rad(10.0) * u(rng), axis).toRotationMatrix();
  P.translation() = 0.5 * u(rng) * direction;
  return P;
}

// This test's own success: converged, within 1 deg and 5 cm of the truth.
bool succeeds(const registration::RegistrationResult& r, const Eigen::Isometry3d& T_gt) {
  const Eigen::Isometry3d E = T_gt.inverse() * r.T_target_source;
  return r.converged && rotation_deg(E) < 1.0 && E.translation().norm() < 0.05;
}

TEST(NativeGicpTest, SucceedsFromFarStartsAtLeastAsOftenAsPclGicp) {
  constexpr unsigned kStarts = 50;
  const auto& settings = outcome().config.pipeline.registration;
  for (const registration::PreparedPair& pair : outcome().star.pairs) {
    const Eigen::Isometry3d T_gt = truth_of(pair);
    std::vector<int> native(kStarts), pcl(kStarts);
    tbb::parallel_for(0u, kStarts, [&](unsigned seed) {
      const Eigen::Isometry3d start = T_gt * perturbation(seed);
      const auto run = [&](Method m) {
        return registration::register_pair(m, *pair.source_base, *pair.target_base, start, settings);
      };
      native[seed] = succeeds(run(Method::kGicpNative), T_gt);
      pcl[seed] = succeeds(run(Method::kGicp), T_gt);
    });
    const int native_ok = std::accumulate(native.begin(), native.end(), 0);
    const int pcl_ok = std::accumulate(pcl.begin(), pcl.end(), 0);
    std::printf("%s -> %s: gicp_native %d / %u, PCL gicp %d / %u\n", pair.source.c_str(), pair.target.c_str(),
                native_ok, kStarts, pcl_ok, kStarts);
    EXPECT_GE(native_ok, pcl_ok) << pair.source;
  }
}

}  // namespace
}  // namespace granary::experiment
