#include "granary/registration/native_engine.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <memory>
#include <deque>
#include <stdexcept>

#include "chunked_sum.hpp"
#include "granary/registration/native_factors.hpp"
#include "granary/registration/nearest_by_hint.hpp"
#include "granary/registration/point_covariances.hpp"

namespace granary::registration {
namespace {

constexpr std::size_t kNoMatch = std::numeric_limits<std::size_t>::max();

struct Correspondence {
  std::size_t target = kNoMatch;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  // M of the cost r^T M r
};

// One registration's use of a model: the settings, the stage's kernel and each source point's
// last match.
struct Problem {
  Problem(const NativeModel& model_, const RegistrationSettings& s)
      : model(model_),
        objective(model_.objective),
        source(model_.source),
        target(model_.target),
        settings(s),
        hints(model_.source.size(), NearestByHint::kNoHint) {}
  const NativeModel& model;
  NativeObjective objective;
  const Points& source;
  const Points& target;
  const RegistrationSettings& settings;
  RobustKernel kernel = RobustKernel::kNone;  // the stage's: none first, then the settings' (align_native)
  // Each source point's last nearest target point, where its next search starts: written by
  // the point's own correspondence only, so the same whatever the thread count.
  mutable std::vector<std::size_t> hints;
};

struct Linear {
  Matrix6d H = Matrix6d::Zero();
  Vector6d b = Vector6d::Zero();
  double cost = 0.0;
  std::size_t count = 0;
  Linear& operator+=(const Linear& o) {
    H += o.H;
    b += o.b;
    cost += o.cost;
    count += o.count;
    return *this;
  }
};

// rho(e) and rho'(e) of a squared error e (Huber and Cauchy on sqrt(e), width k).
double robust_cost(RobustKernel kernel, double k, double e) {
  switch (kernel) {
    case RobustKernel::kHuber:
      return e <= k * k ? e : 2.0 * k * std::sqrt(e) - k * k;
    case RobustKernel::kCauchy:
      return k * k * std::log1p(e / (k * k));
    case RobustKernel::kNone:
      break;
  }
  return e;
}

double robust_weight(RobustKernel kernel, double k, double e) {
  switch (kernel) {
    case RobustKernel::kHuber:
      return e <= k * k ? 1.0 : k / std::sqrt(e);
    case RobustKernel::kCauchy:
      return 1.0 / (1.0 + e / (k * k));
    case RobustKernel::kNone:
      break;
  }
  return 1.0;
}

Correspondence correspondence_of(const Problem& pb, const Eigen::Isometry3d& T, std::size_t i) {
  Correspondence c;
  std::size_t j = 0;
  double sq_m2 = 0.0;
  const double max_m = pb.settings.max_correspondence_distance_m;
  if (!pb.model.target_nearest.nearest(T * pb.source[i], pb.hints[i], j, sq_m2)) return c;
  pb.hints[i] = j;
  if (sq_m2 > max_m * max_m) return c;
  if (pb.model.reciprocal) {
    std::size_t back = 0;
    if (!pb.model.source_tree->nearest(T.inverse() * pb.target[j], back, sq_m2) || back != i) return c;
  }
  if (pb.objective == NativeObjective::kGicp) {
    c.information = gicp_information(T.linear(), pb.model.source_surfaces.covariances[i],
                                     pb.model.target_surfaces.covariances[j]);
  } else {
    const Eigen::Vector3d& n = pb.model.target_surfaces.normals[j];
    if (n.isZero()) return c;
    c.information = n * n.transpose();
  }
  c.target = j;
  return c;
}

std::vector<Correspondence> correspond(const Problem& pb, const Eigen::Isometry3d& T) {
  std::vector<Correspondence> out(pb.source.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 64), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) out[i] = correspondence_of(pb, T, i);
  });
  return out;
}

Linear linearize(const Problem& pb, const Eigen::Isometry3d& T, const std::vector<Correspondence>& corr) {
  return detail::chunked_sum<Linear>(corr.size(), [&](std::size_t i, Linear& sum) {
    const Correspondence& c = corr[i];
    if (c.target == kNoMatch) return;
    const Eigen::Vector3d r = point_residual(T, pb.source[i], pb.target[c.target]);
    const Eigen::Matrix<double, 3, 6> J = point_jacobian(T, pb.source[i]);
    const double e = r.dot(c.information * r);
    const double w = robust_weight(pb.kernel, pb.settings.native.kernel_width, e);
    const Eigen::Matrix<double, 6, 3> JtM = J.transpose() * c.information;
    sum.H += w * JtM * J;
    sum.b += w * JtM * r;
    sum.cost += robust_cost(pb.kernel, pb.settings.native.kernel_width, e);
    ++sum.count;
  });
}

double cost_at(const Problem& pb, const Eigen::Isometry3d& T, const std::vector<Correspondence>& corr) {
  return detail::chunked_sum<double>(corr.size(), [&](std::size_t i, double& sum) {
    const Correspondence& c = corr[i];
    if (c.target == kNoMatch) return;
    const Eigen::Vector3d r = point_residual(T, pb.source[i], pb.target[c.target]);
    sum += robust_cost(pb.kernel, pb.settings.native.kernel_width, r.dot(c.information * r));
  });
}

struct Step {
  std::vector<Correspondence> corr;
  Linear lin;
};

Step linearize_here(const Problem& pb, const Eigen::Isometry3d& T) {
  Step step;
  step.corr = correspond(pb, T);
  step.lin = linearize(pb, T, step.corr);
  if (step.lin.count < 6) {
    throw std::runtime_error(std::to_string(step.lin.count) + " correspondences within max_correspondence_distance_m");
  }
  return step;
}

bool small(const Vector6d& delta, const NativeSettings& s) {
  return delta.head<3>().norm() < s.rotation_epsilon_rad && delta.tail<3>().norm() < s.translation_epsilon_m;
}

}  // namespace

Points to_points(const Cloud& cloud) {
  Points points;
  points.reserve(cloud.size());
  for (const auto& p : cloud) points.emplace_back(p.x, p.y, p.z);
  return points;
}

namespace {

// The motion from pose A to pose B, rotation vector first, as the update's epsilons read it.
Vector6d pose_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Isometry3d d = a.inverse() * b;
  const Eigen::AngleAxisd turn(d.linear());
  Vector6d v;
  v << turn.angle() * turn.axis(), d.translation();
  return v;
}

struct Stage {
  int iterations = 0;
  bool stopped_on_update = false;
  bool stopped_on_cycle = false;
};

// Levenberg-Marquardt from T until the update is small, the iteration returns to a pose of up
// to kCycleLength steps before, no step lowers the cost, or the iterations run out. The return
// is a limit cycle: a few correspondences take turns among two or three sets, each set's
// minimum leads to the next, and the update never falls below the epsilons (the cycle's size is
// the precision the data give).
constexpr std::size_t kCycleLength = 4;

Stage minimise(const Problem& pb, const RegistrationSettings& settings, int max_iterations, Eigen::Isometry3d& T) {
  double lambda = 1e-6;  // Levenberg-Marquardt damping, adapted per step
  Stage stage;
  std::deque<Eigen::Isometry3d> earlier;  // the poses before the last accepted step, newest first
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const Step step = linearize_here(pb, T);
    const Linear& lin = step.lin;
    stage.iterations = iteration + 1;
    bool descended = false;
    for (int attempt = 0; attempt < 10 && !descended; ++attempt) {
      const Vector6d delta = (lin.H + lambda * Matrix6d::Identity()).ldlt().solve(-lin.b);
      const Eigen::Isometry3d T_next = T * se3_exp(delta);
      if (small(delta, settings.native)) {
        T = T_next;
        stage.stopped_on_update = true;
        break;
      }
      if (cost_at(pb, T_next, step.corr) <= lin.cost) {
        const Eigen::Isometry3d one_back = T;
        T = T_next;
        lambda = std::max(lambda / 10.0, 1e-12);
        descended = true;
        for (const Eigen::Isometry3d& before : earlier)
          stage.stopped_on_cycle = stage.stopped_on_cycle || small(pose_difference(before, T), settings.native);
        earlier.push_front(one_back);
        if (earlier.size() > kCycleLength - 1) earlier.pop_back();
      } else {
        lambda *= 10.0;
      }
    }
    if (!descended || stage.stopped_on_cycle) break;
  }
  return stage;
}

}  // namespace

NativeOutput align_native(NativeObjective objective, const Points& source, const Points& target,
                          const Eigen::Isometry3d& T_target_source_init, const RegistrationSettings& settings) {
  const NativeModel model(objective, source, target, settings);
  return align_native(model, T_target_source_init, settings);
}

NativeOutput align_native(const NativeModel& model, const Eigen::Isometry3d& T_target_source_init,
                          const RegistrationSettings& settings) {
  Problem pb(model, settings);
  NativeOutput out;
  Eigen::Isometry3d T = T_target_source_init;
  // A kernel narrows the basin: far from the solution it discounts the very correspondences
  // that pull the estimate in. So the first stage runs without it, and the kernel's stage
  // starts where that one stopped, to settle into the kernel's own minimum.
  Stage stage = minimise(pb, settings, settings.max_iterations, T);
  out.iterations = stage.iterations;
  if (settings.native.kernel != RobustKernel::kNone && out.iterations < settings.max_iterations) {
    pb.kernel = settings.native.kernel;
    stage = minimise(pb, settings, settings.max_iterations - out.iterations, T);
    out.iterations += stage.iterations;
  }
  out.stopped_on_update = stage.stopped_on_update;
  out.stopped_on_cycle = stage.stopped_on_cycle;
  const Linear at_solution = linearize_here(pb, T).lin;
  out.T_target_source = T;
  out.hessian = at_solution.H;
  out.correspondences = at_solution.count;
  return out;
}

}  // namespace granary::registration
