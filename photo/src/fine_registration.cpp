#include "granary/photo/fine_registration.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "granary/core/units.hpp"
#include "granary/photo/bundle_costs.hpp"
#include "granary/photo/collinearity_jacobian.hpp"

namespace granary::photo {
namespace {

// The reduced camera system is dense (every image shares the interior block) and small for a
// network of up to a few hundred images: Ceres' dense Schur complement suits it; beyond, the
// sparse one.
constexpr std::size_t kMaxImagesForDenseSchur = 200;

AdjustmentSize adjust(const Network& net, const std::vector<LocalPlane>& planes, const std::vector<Removal>& removed,
                      const FineSettings& s, int max_iterations, NetworkEstimate* e) {
  ceres::Problem problem;
  AdjustmentSize a = add_fine_residuals(net, planes, removed, s, e, &problem);
  a.unknowns = problem.NumParameters();
  ceres::Solver::Options options;
  options.linear_solver_type =
      e->cameras.eops.size() <= kMaxImagesForDenseSchur ? ceres::DENSE_SCHUR : ceres::SPARSE_SCHUR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-13;
  options.num_threads = s.threads;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  a.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  return a;
}

// Image residuals of the kept tie points: the sum of squares, and the tie points with one beyond
// the limit marked as gross.
double image_residuals(const Network& net, const FineSettings& s, const NetworkEstimate& e,
                       std::vector<Removal>* removed, int* count) {
  double sum2 = 0.0;
  *count = 0;
  for (std::size_t t = 0; t < net.tie_points.size(); ++t) {
    if ((*removed)[t] != Removal::kKept) continue;
    bool gross = false;
    double point_sum2 = 0.0;
    for (const Observation& o : net.tie_points[t].observations) {
      Eigen::Vector2d px;
      project(e.cameras.eops[o.image].data(), e.cameras.iop.data(), e.points_m[t].data(), e.cameras.camera.width_px,
              e.cameras.camera.height_px, px.data());
      const double r2 = (px - o.pixel).squaredNorm();
      gross = gross || std::sqrt(r2) > s.residual_limit_px;
      point_sum2 += r2;
    }
    if (gross) {
      (*removed)[t] = Removal::kResidual;
      continue;
    }
    sum2 += point_sum2;
    *count += 2 * static_cast<int>(net.tie_points[t].observations.size());
  }
  return sum2;
}

// Steps 2-4: each kept tie point's cloud plane, and the normal test. A plane that fails the test is
// not used this round (the point may still be far from its own surface); the tie points whose
// planes fail in the last round are the gross ones it removes.
std::vector<LocalPlane> cloud_planes_of(const Network& net, const CloudPlanes& cloud, const NetworkEstimate& e,
                                        const FineSettings& s, const std::vector<Removal>& removed,
                                        std::vector<bool>* failed) {
  std::vector<LocalPlane> planes(net.tie_points.size());
  for (std::size_t t = 0; t < net.tie_points.size(); ++t) {
    (*failed)[t] = false;
    if (removed[t] != Removal::kKept) continue;
    planes[t] = cloud.fit(e.points_m[t], s.plane_fit);
    Eigen::Vector3d n;
    if (planes[t].valid && tie_plane_normal(e.cameras, net.tie_points[t], e.points_m[t], &n) &&
        !passes_normal_test(n, planes[t], s.normal_limit_deg)) {
      planes[t].valid = false;
      (*failed)[t] = true;
    }
  }
  return planes;
}

}  // namespace

AdjustmentSize add_fine_residuals(const Network& net, const std::vector<LocalPlane>& planes,
                                  const std::vector<Removal>& removed, const FineSettings& s, NetworkEstimate* e,
                                  ceres::Problem* problem) {
  AdjustmentSize a;
  CameraSet& cams = e->cameras;
  for (std::size_t t = 0; t < net.tie_points.size(); ++t) {
    if (removed[t] != Removal::kKept) continue;
    for (const Observation& o : net.tie_points[t].observations) {
      problem->AddResidualBlock(
          new AnalyticCollinearityCost(o.pixel, cams.camera.width_px, cams.camera.height_px, s.pixel_sigma_px),
          new ceres::HuberLoss(s.huber_sigmas), cams.eops[o.image].data(), cams.iop.data(), e->points_m[t].data());
      ++a.observations;
    }
    if (!planes[t].valid) continue;
    problem->AddResidualBlock(PointOnPlaneCost::create(planes[t].normal, planes[t].centroid, s.plane_sigma_m),
                              new ceres::HuberLoss(s.huber_sigmas), e->points_m[t].data());
    ++a.planes;
  }
  return a;
}

bool passes_normal_test(const Eigen::Vector3d& tie_plane_normal, const LocalPlane& cloud_plane, double limit_deg) {
  return normal_angle_rad(tie_plane_normal, cloud_plane.normal) <= limit_deg * core::kPi / 180.0;
}

bool tie_plane_normal(const CameraSet& cameras, const TiePoint& tie, const Eigen::Vector3d& point,
                      Eigen::Vector3d* normal) {
  const Triangulated q1 = triangulate(cameras, image_points(tie, 0));
  const Triangulated q2 = triangulate(cameras, image_points(tie, 1));
  if (!q1.valid || !q2.valid) return false;
  const Eigen::Vector3d n = (q1.point_m - point).cross(q2.point_m - point);
  if (!(n.norm() > 0.0)) return false;
  *normal = n.normalized();
  return true;
}

std::vector<bool> planes_in_use(const std::vector<LocalPlane>& planes, const std::vector<Removal>& removed) {
  std::vector<bool> used(planes.size());
  for (std::size_t t = 0; t < planes.size(); ++t) used[t] = removed[t] == Removal::kKept && planes[t].valid;
  return used;
}

bool planes_alternate(const std::vector<bool>& two_back, const std::vector<bool>& one_back,
                      const std::vector<bool>& now) {
  return !two_back.empty() && now == two_back && now != one_back;
}

FineResult fine_registration(const Network& net, const CloudPlanes& cloud, const NetworkEstimate& start,
                             const FineSettings& s) {
  FineResult result;
  result.estimate = start;
  result.removed.assign(net.tie_points.size(), Removal::kKept);
  NetworkEstimate& e = result.estimate;
  std::vector<bool> failed(net.tie_points.size(), false);
  std::vector<bool> used_two_back, used_one_back;  // the planes the last two rounds used
  std::vector<LocalPlane> planes_adjusted;         // the last adjustment's planes
  std::vector<bool> failed_adjusted;               // and its normal-test failures
  for (result.rounds = 0; result.rounds < s.max_rounds; ++result.rounds) {
    result.planes = cloud_planes_of(net, cloud, e, s, result.removed, &failed);
    const std::vector<LocalPlane>& planes = result.planes;
    const std::vector<bool> used = planes_in_use(planes, result.removed);
    if (planes_alternate(used_two_back, used_one_back, used)) {
      // The estimate is the last adjustment's: report its planes and its normal-test failures.
      result.planes = std::move(planes_adjusted);
      failed = std::move(failed_adjusted);
      result.reason = "the cloud planes alternate between two sets, round after round";
      break;
    }
    used_two_back = std::move(used_one_back);
    used_one_back = used;
    double distance_sum = 0.0;
    int valid = 0;
    for (std::size_t t = 0; t < planes.size(); ++t) {
      if (result.removed[t] != Removal::kKept || !planes[t].valid) continue;
      distance_sum += std::abs(planes[t].distance(e.points_m[t]));
      ++valid;
    }
    result.planes_used = valid;
    result.mean_plane_distance_m = valid > 0 ? distance_sum / valid : 0.0;
    if (valid == 0) {
      result.reason = "no tie point has a cloud plane";
      return result;
    }
    if (result.rounds > 0 && result.mean_plane_distance_m < s.distance_stop_m) {
      result.converged = true;
      result.reason = "mean tie-point-to-plane distance below the limit";
      break;
    }
    planes_adjusted = planes;
    failed_adjusted = failed;
    const std::vector<Eigen::Vector3d> before = e.points_m;
    const bool first_of_several = result.rounds == 0 && s.max_rounds > 1;
    const AdjustmentSize a =
        adjust(net, planes, result.removed, s, first_of_several ? s.first_round_iterations : s.max_iterations, &e);
    result.solver_iterations += a.iterations;
    int coordinates = 0;
    const auto kept_before = std::count(result.removed.begin(), result.removed.end(), Removal::kKept);
    const double sum2 = image_residuals(net, s, e, &result.removed, &coordinates);
    result.image_rmse_px = std::sqrt(sum2 / std::max(1, coordinates));
    const double redundancy = 2.0 * a.observations + a.planes - a.unknowns;
    result.predicted_image_rmse_px =
        s.pixel_sigma_px * std::sqrt(std::max(0.0, redundancy) / (2.0 * a.observations + a.planes));
    double c2 = 0.0;
    for (std::size_t t = 0; t < before.size(); ++t) c2 += (e.points_m[t] - before[t]).squaredNorm();
    const double correction_rmse_gsd = std::sqrt(c2 / (3.0 * std::max<std::size_t>(1, before.size()))) / net.gsd_m;
    const bool none_removed = std::count(result.removed.begin(), result.removed.end(), Removal::kKept) == kept_before;
    if (none_removed && correction_rmse_gsd < s.correction_rmse_stop) {
      result.converged = true;
      result.reason = "RMSE of the corrections below the threshold";
      ++result.rounds;
      break;
    }
  }
  if (!result.converged && result.reason.empty()) result.reason = "round limit reached";
  for (std::size_t t = 0; t < failed.size(); ++t) {
    if (failed[t] && result.removed[t] == Removal::kKept) result.removed[t] = Removal::kNormal;
  }
  return result;
}

}  // namespace granary::photo
