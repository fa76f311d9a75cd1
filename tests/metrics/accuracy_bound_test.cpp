#include "granary/metrics/accuracy_bound.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "granary/core/random.hpp"

namespace granary::metrics {
namespace {

struct PlaneSample {
  BoundSample sample;
  double offset = 0.0;  // d of the true plane n . y + d = 0
};

// Points on the faces of an axis-aligned room seen from a sensor at the origin, on a grid of
// `step`, keeping those not seen at grazing incidence (the noise model's floor is not in play).
std::vector<PlaneSample> room(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double step,
                              const std::vector<int>& faces, double sigma) {
  std::vector<PlaneSample> out;
  for (int face : faces) {  // 0..5: -x, +x, -y, +y, -z, +z walls
    const int axis = face / 2;
    const bool high = face % 2 == 1;
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (double a = lo[u] + step / 2; a < hi[u]; a += step) {
      for (double b = lo[v] + step / 2; b < hi[v]; b += step) {
        Eigen::Vector3d p;
        p[axis] = high ? hi[axis] : lo[axis];
        p[u] = a;
        p[v] = b;
        PlaneSample s;
        s.sample.point_m = p;
        s.sample.normal = Eigen::Vector3d::Unit(axis) * (high ? -1.0 : 1.0);  // facing the sensor
        s.sample.ray_direction = p.normalized();
        s.sample.range_sigma_m = sigma;
        s.offset = -s.sample.normal.dot(p);
        if (std::abs(s.sample.normal.dot(s.sample.ray_direction)) < 0.3) continue;
        out.push_back(s);
      }
    }
  }
  return out;
}

std::vector<BoundSample> samples_of(const std::vector<PlaneSample>& points) {
  std::vector<BoundSample> out;
  for (const auto& p : points) out.push_back(p.sample);
  return out;
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& omega) {
  const double angle = omega.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}

TEST(AccuracyBoundTest, JacobianMatchesNumericDerivative) {
  const Eigen::Vector3d p(2.0, -1.5, 0.7);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const double d = -0.4;
  const auto residual = [&](const Vector6d& x) { return n.dot(exp_so3(x.head<3>()) * p + x.tail<3>()) + d; };
  const Vector6d analytic = point_to_plane_jacobian(p, n);
  for (int k = 0; k < 6; ++k) {
    const double h = 1e-6;
    const Vector6d e = Vector6d::Unit(k) * h;
    const double numeric = (residual(e) - residual(-e)) / (2 * h);
    EXPECT_NEAR(analytic[k], numeric, 1e-8) << axis_name(k);
  }
}

TEST(AccuracyBoundTest, GrazingIncidenceIsFloored) {
  BoundSample s;
  s.normal = Eigen::Vector3d::UnitZ();
  s.ray_direction = Eigen::Vector3d(1.0, 0.0, 0.01).normalized();
  s.range_sigma_m = 0.02;
  AccuracyBoundSettings settings;
  settings.min_incidence_cos = 0.25;
  EXPECT_NEAR(normal_sigma_m(s, settings), 0.02 * settings.min_incidence_cos, 1e-12);
  s.ray_direction = Eigen::Vector3d(0.0, 0.6, -0.8);
  EXPECT_NEAR(normal_sigma_m(s, settings), 0.016, 1e-12);
}

// Monte Carlo: noisy returns of a box room, aligned back onto the true planes by weighted
// Gauss-Newton point-to-plane from a perturbed start; the spread of the solutions is the bound.
TEST(AccuracyBoundTest, BoundPredictsMonteCarloStdOfPointToPlaneAlignment) {
  const double sigma = 0.03;
  const auto points = room({-6.0, -3.0, -1.5}, {4.0, 5.0, 2.5}, 0.5, {0, 1, 2, 3, 4, 5}, sigma);
  ASSERT_GT(points.size(), 300u);
  const AccuracyBoundSettings settings;
  const AccuracyBound bound = accuracy_bound(samples_of(points), settings);
  ASSERT_TRUE(bound.valid) << bound.reason;
  EXPECT_TRUE(bound.weak_directions.empty());

  const int trials = 300;
  const std::uint64_t seed = core::derive_seed(42, core::stream_id("accuracy-bound-monte-carlo"));
  std::vector<Vector6d> solutions;
  for (int trial = 0; trial < trials; ++trial) {
    // Noisy returns along each ray, then a start 1 deg / 5 cm off: the solver must find x such
    // that Exp(omega) p + tau lies on the planes.
    std::vector<Eigen::Vector3d> noisy;
    std::uint64_t draw = static_cast<std::uint64_t>(trial) * 100000;
    for (const auto& p : points) {
      noisy.push_back(p.sample.point_m + sigma * core::standard_normal(seed, draw++) * p.sample.ray_direction);
    }
    Eigen::Matrix3d R = exp_so3(Eigen::Vector3d(0.01, -0.012, 0.015));
    Eigen::Vector3d t(0.05, -0.03, 0.04);
    for (int iteration = 0; iteration < 10; ++iteration) {
      Matrix6d H = Matrix6d::Zero();
      Vector6d g = Vector6d::Zero();
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3d& n = points[i].sample.normal;
        const Eigen::Vector3d q = R * noisy[i] + t;  // current alignment, left increment
        const double r = n.dot(q) + points[i].offset;
        const Vector6d a = point_to_plane_jacobian(q, n);
        const double w = 1.0 / std::pow(normal_sigma_m(points[i].sample, settings), 2);
        H.noalias() += w * a * a.transpose();
        g.noalias() += w * r * a;
      }
      const Vector6d dx = -H.ldlt().solve(g);
      const Eigen::Matrix3d dR = exp_so3(dx.head<3>());
      R = dR * R;
      t = dR * t + dx.tail<3>();
      if (dx.norm() < 1e-12) break;
    }
    Vector6d x;
    const Eigen::AngleAxisd aa(R);
    x << aa.angle() * aa.axis(), t;
    solutions.push_back(x);
  }
  Vector6d mean = Vector6d::Zero();
  for (const auto& x : solutions) mean += x / trials;
  Vector6d variance = Vector6d::Zero();
  for (const auto& x : solutions) variance += (x - mean).cwiseAbs2() / (trials - 1);
  Vector6d predicted;
  predicted << bound.rotation_std_rad, bound.translation_std_m;
  for (int k = 0; k < 6; ++k) {
    const double empirical = std::sqrt(variance[k]);
    EXPECT_NEAR(empirical / predicted[k], 1.0, 0.2)
        << axis_name(k) << ": Monte Carlo " << empirical << ", bound " << predicted[k];
  }
}

TEST(AccuracyBoundTest, CorridorWarnsThatTranslationAlongItIsUnobservable) {
  // A long hall along x: two side walls and the floor, no end walls (and no ceiling).
  const auto points = room({-40.0, -2.0, -1.5}, {40.0, 2.0, 3.0}, 0.5, {2, 3, 4}, 0.02);
  const AccuracyBound bound = accuracy_bound(samples_of(points), {});
  ASSERT_FALSE(bound.weak_directions.empty());
  EXPECT_EQ(bound.weak_directions.front().axis, "translation along x");
  EXPECT_NE(bound.weak_directions.front().message.find("translation along x is unobservable"), std::string::npos);
  EXPECT_FALSE(bound.valid);
  EXPECT_NE(bound.reason.find("translation along x"), std::string::npos) << bound.reason;
}

TEST(AccuracyBoundTest, CorridorWithAnEndWallIsObservable) {
  const auto points = room({-40.0, -2.0, -1.5}, {40.0, 2.0, 3.0}, 0.5, {1, 2, 3, 4}, 0.02);
  const AccuracyBound bound = accuracy_bound(samples_of(points), {});
  EXPECT_TRUE(bound.valid) << bound.reason;
  for (const auto& w : bound.weak_directions) EXPECT_NE(w.axis, "translation along x") << w.message;
}

TEST(AccuracyBoundTest, NoSamplesIsAReportedResult) {
  const AccuracyBound bound = accuracy_bound({}, {});
  EXPECT_FALSE(bound.valid);
  EXPECT_FALSE(bound.reason.empty());
}

}  // namespace
}  // namespace granary::metrics
