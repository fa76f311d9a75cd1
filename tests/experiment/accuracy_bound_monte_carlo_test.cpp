// The two-cloud accuracy bound is a lower bound an estimator can nearly reach: Monte-Carlo
// trials of the default scene's sparse-dense pair (front -> top, the paper's box), the
// simulator's noise model drawn afresh on the noise-free returns, aligned by the weighted least
// squares estimator that knows which plane each return hit but neither the planes nor the pose.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "granary/core/random.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/metrics/accuracy_bound.hpp"
#include "granary/registration/preprocess.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::experiment {
namespace {

using metrics::BoundSample;
using metrics::Matrix6d;
using metrics::Vector6d;

// The noise-free returns of `name` on known planes inside the pair's box, in the source frame F.
std::vector<BoundSample> returns_in_box(const ExperimentConfig& c, const scenes::Scene& scene,
                                        const std::vector<SimulatedSensor>& sensors, const std::string& name,
                                        const std::string& source, double sigma_m) {
  const auto find = [&](const std::string& n) -> const SimulatedSensor& {
    for (const auto& s : sensors)
      if (s.mount.name == n) return s;
    throw std::runtime_error("no sensor " + n);
  };
  const SimulatedSensor& sensor = find(name);
  const SimulatedSensor& src = find(source);
  const Eigen::Isometry3d T_source_world = (c.T_world_base * src.mount.T_base_sensor).inverse();
  const Eigen::Isometry3d T_source_sensor = src.mount.T_base_sensor.inverse() * sensor.mount.T_base_sensor;
  const registration::CropBox& box = c.pipeline.crop_boxes_base.at(source);
  std::vector<BoundSample> out;
  for (const auto& p : sensor.scan) {
    const Eigen::Vector3d point = p.getVector3fMap().cast<double>();
    const Eigen::Vector3d base = sensor.mount.T_base_sensor * point;
    if (p.plane_id < 0 || (base.array() < box.min_m.array()).any() || (base.array() > box.max_m.array()).any())
      continue;
    BoundSample s;
    s.point_m = T_source_sensor * point;
    s.normal = T_source_world.linear() * scene.planes()[p.plane_id].normal;
    s.ray_direction = T_source_sensor.linear() * point.normalized();
    s.range_sigma_m = sigma_m;
    s.plane = p.plane_id;
    out.push_back(s);
  }
  return out;
}

struct Plane {
  Eigen::Vector3d normal, centre;
  double offset = 0.0;  // e of n . (y - centre) + e
};

struct Blocks {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
};

void tangents(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d seed = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(seed).normalized();
  v = n.cross(u);
}

// Weighted least squares over the correction [omega; tau] (left, in F) and every plane, from
// the truth; weights from the noise model. Returns the correction's [omega; tau].
Vector6d align(const std::vector<BoundSample>& src, const std::vector<Eigen::Vector3d>& src_noisy,
               const std::vector<BoundSample>& tgt, const std::vector<Eigen::Vector3d>& tgt_noisy,
               std::map<int, Plane> planes) {
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  for (int iteration = 0; iteration < 6; ++iteration) {
    Matrix6d H = Matrix6d::Zero();
    Vector6d b = Vector6d::Zero();
    std::map<int, Blocks> blocks;
    const auto add = [&](const BoundSample& s, const Eigen::Vector3d& y, bool is_source) {
      const Plane& pl = planes.at(s.plane);
      Eigen::Vector3d u, v;
      tangents(pl.normal, u, v);
      const Eigen::Vector3d q = is_source ? Eigen::Vector3d(E * y) : y;
      const double r = pl.normal.dot(q - pl.centre) + pl.offset;
      const double sigma = metrics::normal_sigma_m(s, {});
      const double w = 1.0 / (sigma * sigma);
      const Eigen::Vector3d gk(u.dot(q - pl.centre), v.dot(q - pl.centre), 1.0);
      Blocks& bl = blocks[s.plane];
      bl.C += w * gk * gk.transpose();
      bl.g += w * r * gk;
      if (!is_source) return;
      const Vector6d a = metrics::point_to_plane_jacobian(q, pl.normal);
      H += w * a * a.transpose();
      b += w * r * a;
      bl.B += w * a * gk.transpose();
    };
    for (std::size_t i = 0; i < src.size(); ++i) add(src[i], src_noisy[i], true);
    for (std::size_t i = 0; i < tgt.size(); ++i) add(tgt[i], tgt_noisy[i], false);
    Matrix6d S = H;
    Vector6d rhs = b;
    for (const auto& [id, bl] : blocks) {
      const Eigen::Matrix3d Ci = bl.C.inverse();
      S -= bl.B * Ci * bl.B.transpose();
      rhs -= bl.B * Ci * bl.g;
    }
    const Vector6d dx = -S.ldlt().solve(rhs);
    for (auto& [id, pl] : planes) {
      const Blocks& bl = blocks.at(id);
      const Eigen::Vector3d beta = -bl.C.inverse() * (bl.g + bl.B.transpose() * dx);
      Eigen::Vector3d u, v;
      tangents(pl.normal, u, v);
      pl.normal = (pl.normal + beta[0] * u + beta[1] * v).normalized();
      pl.offset += beta[2];
    }
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    const double angle = dx.head<3>().norm();
    if (angle > 0) step.linear() = Eigen::AngleAxisd(angle, dx.head<3>() / angle).toRotationMatrix();
    step.translation() = dx.tail<3>();
    E = step * E;
    if (dx.norm() < 1e-12) break;
  }
  const Eigen::AngleAxisd aa(E.linear());
  Vector6d x;
  x << aa.angle() * aa.axis(), E.translation();
  return x;
}

TEST(AccuracyBoundMonteCarloTest, KnownCorrespondenceLeastSquaresReachesButDoesNotBeatTheTwoCloudBound) {
  ExperimentConfig c = default_experiment();
  std::map<std::string, double> sigma;
  for (auto& mount : c.rig.sensors) {
    ASSERT_EQ(mount.model.physics.range_noise_per_m, 0.0) << mount.name;
    sigma[mount.name] = mount.model.physics.range_noise_sigma_m;
    mount.model.physics.range_noise_sigma_m = 0.0;  // the trials draw the noise themselves
  }
  const scenes::Scene scene = scenes::build_scene(c.scene);
  const std::vector<SimulatedSensor> sensors = simulate_sensors(c, scene);
  const std::vector<BoundSample> src = returns_in_box(c, scene, sensors, "front", "front", sigma["front"]);
  const std::vector<BoundSample> tgt = returns_in_box(c, scene, sensors, "top", "front", sigma["top"]);
  ASSERT_GT(src.size(), 1000u);
  ASSERT_GT(tgt.size(), 500u);
  const metrics::AccuracyBound bound = metrics::two_cloud_accuracy_bound(src, tgt, {});
  ASSERT_TRUE(bound.valid) << bound.reason;
  Vector6d bound_std;
  bound_std << bound.rotation_std_rad, bound.translation_std_m;

  std::map<int, Plane> planes;  // the truth, where each trial's estimator starts
  for (const auto* cloud : {&src, &tgt}) {
    for (const auto& s : *cloud) {
      Plane& p = planes[s.plane];
      p.normal = s.normal;
      p.centre += s.point_m;  // summed here, divided below
      p.offset += 1.0;
    }
  }
  for (auto& [id, p] : planes) {
    p.centre /= p.offset;
    p.offset = 0.0;  // the centre of noise-free returns lies on the plane
  }

  const int trials = 200;
  const std::uint64_t seed = core::derive_seed(7, core::stream_id("two-cloud-bound-monte-carlo"));
  std::vector<Vector6d> errors(trials);
  tbb::parallel_for(0, trials, [&](int trial) {
    std::uint64_t draw = static_cast<std::uint64_t>(trial) * (src.size() + tgt.size());
    const auto noisy = [&](const std::vector<BoundSample>& cloud) {
      std::vector<Eigen::Vector3d> out;
      for (const auto& s : cloud)
        out.push_back(s.point_m + s.range_sigma_m * core::standard_normal(seed, draw++) * s.ray_direction);
      return out;
    };
    const std::vector<Eigen::Vector3d> src_noisy = noisy(src);
    const std::vector<Eigen::Vector3d> tgt_noisy = noisy(tgt);
    errors[trial] = align(src, src_noisy, tgt, tgt_noisy, planes);
  });
  for (int k = 0; k < 6; ++k) {
    double sum_sq = 0.0;
    for (const auto& e : errors) sum_sq += e[k] * e[k];
    const double rms = std::sqrt(sum_sq / trials);
    // 200 trials estimate an RMS to about 5% (1 / sqrt(2 * 200)): three of those below.
    EXPECT_GE(rms, 0.85 * bound_std[k]) << metrics::axis_name(k) << ": RMS " << rms << ", bound " << bound_std[k];
    EXPECT_LE(rms, 1.5 * bound_std[k]) << metrics::axis_name(k) << ": RMS " << rms << ", bound " << bound_std[k];
  }
}

}  // namespace
}  // namespace granary::experiment
