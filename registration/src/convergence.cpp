#include "granary/registration/convergence.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "granary/registration/kdtree.hpp"

namespace granary::registration {
namespace {

void require(bool condition, const std::string& field, const std::string& expected) {
  if (!condition) throw std::invalid_argument("convergence." + field + ": expected " + expected);
}

// The correction moved into the source sensor's frame, where each sensor's initial error was
// drawn: E = T_base_source_init^-1 * C * T_base_source_init. The pair's relative error has, per
// axis, twice one sensor's variance, and the target's rotation error swings the source's origin
// by the lever arm L between the two sensors.
double prior_chi2(const Eigen::Isometry3d& C, const Eigen::Isometry3d& T_base_source_init,
                  const Eigen::Isometry3d& T_base_target_init, const ConvergenceSettings& s) {
  if (s.prior_rotation_sigma_rad <= 0.0 && s.prior_translation_sigma_m <= 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const Eigen::Isometry3d E = T_base_source_init.inverse() * C * T_base_source_init;
  const Eigen::AngleAxisd rotation(E.linear());
  const double lever_m = (T_base_source_init.translation() - T_base_target_init.translation()).norm();
  const double var_rotation = 2.0 * s.prior_rotation_sigma_rad * s.prior_rotation_sigma_rad;
  const double var_translation = 2.0 * s.prior_translation_sigma_m * s.prior_translation_sigma_m +
                                 s.prior_rotation_sigma_rad * s.prior_rotation_sigma_rad * lever_m * lever_m;
  const double angle = rotation.angle();
  const double rotation_term = var_rotation > 0.0 ? angle * angle / var_rotation : (angle > 0.0 ? HUGE_VAL : 0.0);
  const double shift = E.translation().squaredNorm();
  const double translation_term = var_translation > 0.0 ? shift / var_translation : (shift > 0.0 ? HUGE_VAL : 0.0);
  return rotation_term + translation_term;
}

// A point with a planar neighbourhood in the other cloud: the plane's centroid and unit
// normal. A source point (registered) on a target plane, or a target point on a plane of the
// registered source, which moves with the source.
struct PlanePoint {
  Eigen::Vector3d p;
  Eigen::Vector3d mean;
  Eigen::Vector3d normal;
  bool on_source_plane = false;
  double residual() const { return std::abs(normal.dot(p - mean)); }
};

Points points_of(const Cloud& cloud, const Eigen::Isometry3d& T) {
  Points out;
  out.reserve(cloud.size());
  for (const auto& p : cloud) out.push_back(T * p.getVector3fMap().cast<double>());
  return out;
}

// The points of `from` that have a local plane (plane_k nearest, the nearest within reach) in
// `to`.
std::vector<PlanePoint> plane_points(const Points& from, const Points& to, bool on_source_plane,
                                     const ConvergenceSettings& s) {
  std::vector<PlanePoint> planes;
  if (to.size() < static_cast<std::size_t>(s.plane_k)) return planes;
  const KdTree tree(to);
  const double reach_sq = s.plane_reach_m * s.plane_reach_m;
  for (const Eigen::Vector3d& p : from) {
    const std::vector<std::size_t> near = tree.nearest_k(p, static_cast<std::size_t>(s.plane_k));
    if (near.size() < 3 || (to[near[0]] - p).squaredNorm() > reach_sq) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t i : near) mean += to[i];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t i : near) covariance += (to[i] - mean) * (to[i] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    // A line (one scan ring) has no plane to measure against.
    if (!(solver.eigenvalues()[1] >= 0.01 * solver.eigenvalues()[2])) continue;
    planes.push_back({p, mean, solver.eigenvectors().col(0), on_source_plane});
  }
  return planes;
}

struct Refinement {
  Eigen::Isometry3d D = Eigen::Isometry3d::Identity();  // the left correction of C, base frame
  bool solved = true;  // false: the planes leave a direction unconstrained
};

// Where the symmetric point-to-plane objective of these planes, held fixed, would move the
// result: a result at its minimum stays; one left short of it (a method's own bias, a coarse
// NDT cell, a slide along a weakly held direction) moves. Both directions, because the planes
// of a sparse cloud come from ring neighbourhoods and tilt; the dense cloud's planes hold them
// to account. Gauss-Newton about the points' centroid (rotation scaled by the points' spread,
// for conditioning) with Cauchy weights at the inlier distance.
Refinement refine_on_planes(const std::vector<PlanePoint>& planes, const ConvergenceSettings& s) {
  Refinement out;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& q : planes) centre += q.p;
  centre /= static_cast<double>(planes.size());
  double spread_sq = 0.0;
  for (const auto& q : planes) spread_sq += (q.p - centre).squaredNorm();
  const double spread_m = std::sqrt(spread_sq / static_cast<double>(planes.size()));
  const double scale = 1.0 / (s.plane_inlier_distance_m * s.plane_inlier_distance_m);
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    double weight_sum = 0.0;
    const Eigen::Isometry3d D_inverse = out.D.inverse();
    for (const auto& q : planes) {
      // Moving the source by D moves a target point on a source plane by D^-1, to first order
      // the opposite Jacobian.
      const Eigen::Vector3d p = q.on_source_plane ? D_inverse * q.p : out.D * q.p;
      const double r = q.normal.dot(p - q.mean);
      const double w = 1.0 / (1.0 + r * r * scale);
      Eigen::Matrix<double, 6, 1> J;
      J << (p - centre).cross(q.normal) / spread_m, q.normal;
      if (q.on_source_plane) J = -J;
      H += w * J * J.transpose();
      g += w * J * r;
      weight_sum += w;
    }
    // Each row has unit length in translation, so the weakest eigenvalue per unit weight is the
    // share of a point's information along the weakest direction. Below a thousandth (normals
    // leaning into it by 2 degrees on average) only the normals' own noise holds it.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(H, Eigen::EigenvaluesOnly);
    if (!(eigen.eigenvalues()[0] > 1e-3 * weight_sum)) {
      out.solved = false;
      return out;
    }
    const Eigen::Matrix<double, 6, 1> delta = -H.ldlt().solve(g);
    if (!delta.allFinite()) {
      out.solved = false;
      return out;
    }
    const Eigen::Vector3d omega = delta.head<3>() / spread_m;
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    if (omega.norm() > 0.0) step.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    step.translation() = centre - step.linear() * centre + delta.tail<3>();
    out.D = step * out.D;
    if (omega.norm() < 1e-7 && delta.tail<3>().norm() < 1e-6) break;
  }
  return out;
}

}  // namespace

std::string to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::kConverged:
      return "converged";
    case Verdict::kNotConverged:
      return "not converged";
    case Verdict::kUnknown:
      return "unknown";
  }
  return "unknown";
}

void ConvergenceSettings::validate() const {
  require(prior_rotation_sigma_rad >= 0 && std::isfinite(prior_rotation_sigma_rad), "prior_rotation_sigma",
          "a non-negative angle");
  require(prior_translation_sigma_m >= 0 && std::isfinite(prior_translation_sigma_m), "prior_translation_sigma_m",
          "a non-negative distance");
  require(max_prior_chi2 > 0, "max_prior_chi2", "a positive number");
  require(plane_k >= 3, "plane_k", "at least 3 neighbours");
  require(plane_reach_m > 0, "plane_reach_m", "a positive distance");
  require(plane_inlier_distance_m > 0, "plane_inlier_distance_m", "a positive distance");
  require(min_plane_inlier_ratio >= 0 && min_plane_inlier_ratio <= 1, "min_plane_inlier_ratio", "a ratio in [0, 1]");
  require(max_refine_rotation_rad > 0 && !std::isnan(max_refine_rotation_rad), "max_refine_rotation",
          "a positive angle");
  require(max_refine_translation_m > 0 && !std::isnan(max_refine_translation_m), "max_refine_translation_m",
          "a positive distance");
}

ConvergenceEvidence convergence_evidence(const Cloud& source_base, const Cloud& target_base,
                                         const Eigen::Isometry3d& T_target_base_source_base,
                                         const Eigen::Isometry3d& T_base_source_init,
                                         const Eigen::Isometry3d& T_base_target_init, const ConvergenceSettings& s) {
  ConvergenceEvidence e;
  e.prior_chi2 = prior_chi2(T_target_base_source_base, T_base_source_init, T_base_target_init, s);
  const Points source = points_of(source_base, T_target_base_source_base);
  const Points target = points_of(target_base, Eigen::Isometry3d::Identity());
  std::vector<PlanePoint> planes = plane_points(source, target, false, s);
  e.plane_scored_points = planes.size();
  e.plane_residual_median_m = std::numeric_limits<double>::quiet_NaN();
  e.plane_inlier_ratio = std::numeric_limits<double>::quiet_NaN();
  e.refine_rotation_rad = std::numeric_limits<double>::quiet_NaN();
  e.refine_translation_m = std::numeric_limits<double>::quiet_NaN();
  if (planes.empty()) return e;
  std::vector<double> residuals;
  residuals.reserve(planes.size());
  for (const auto& q : planes) residuals.push_back(q.residual());
  const auto inliers =
      std::count_if(residuals.begin(), residuals.end(), [&](double r) { return r <= s.plane_inlier_distance_m; });
  e.plane_inlier_ratio = static_cast<double>(inliers) / static_cast<double>(residuals.size());
  const auto mid = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), mid, residuals.end());
  e.plane_residual_median_m = *mid;
  if (planes.size() < s.min_scored_points) return e;
  const std::vector<PlanePoint> reverse = plane_points(target, source, true, s);
  planes.insert(planes.end(), reverse.begin(), reverse.end());
  // The refinement as a change of T_target_source = T_base_target_init^-1 * C * T_base_source_init,
  // the transform whose error success is judged on.
  const Refinement refinement = refine_on_planes(planes, s);
  if (!refinement.solved) return e;
  const Eigen::Isometry3d T_before = T_base_target_init.inverse() * T_target_base_source_base * T_base_source_init;
  const Eigen::Isometry3d T_after =
      T_base_target_init.inverse() * refinement.D * T_target_base_source_base * T_base_source_init;
  e.refine_rotation_rad = Eigen::AngleAxisd(refinement.D.linear()).angle();
  e.refine_translation_m = (T_after.translation() - T_before.translation()).norm();
  return e;
}

Verdict judge(const ConvergenceEvidence& e, const ConvergenceSettings& s, std::string& reason) {
  if (!std::isnan(e.prior_chi2) && e.prior_chi2 > s.max_prior_chi2) {
    reason = "correction beyond the initial-error prior";
    return Verdict::kNotConverged;
  }
  if (e.plane_scored_points < s.min_scored_points) {
    reason = "too few source points on planes of the target to judge";
    return Verdict::kUnknown;
  }
  if (e.plane_inlier_ratio < s.min_plane_inlier_ratio) {
    reason = "too few source points on the target's surface";
    return Verdict::kNotConverged;
  }
  if (std::isnan(e.refine_rotation_rad) || std::isnan(e.refine_translation_m)) {
    reason = "the surfaces leave a direction of the pose unconstrained";
    return Verdict::kUnknown;
  }
  if (e.refine_rotation_rad > s.max_refine_rotation_rad || e.refine_translation_m > s.max_refine_translation_m) {
    reason = "the surfaces' own minimum lies beyond the tolerance";
    return Verdict::kNotConverged;
  }
  reason = "converged";
  return Verdict::kConverged;
}

}  // namespace granary::registration
