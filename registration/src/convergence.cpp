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

// Distances of the registered source points to the local planes of the target.
std::vector<double> plane_residuals(const Cloud& source_base, const Cloud& target_base, const Eigen::Isometry3d& C,
                                    const ConvergenceSettings& s) {
  Points target;
  target.reserve(target_base.size());
  for (const auto& p : target_base) target.push_back(p.getVector3fMap().cast<double>());
  std::vector<double> residuals;
  if (target.size() < static_cast<std::size_t>(s.plane_k)) return residuals;
  const KdTree tree(target);
  const double reach_sq = s.plane_reach_m * s.plane_reach_m;
  for (const auto& point : source_base) {
    const Eigen::Vector3d p = C * point.getVector3fMap().cast<double>();
    const std::vector<std::size_t> near = tree.nearest_k(p, static_cast<std::size_t>(s.plane_k));
    if (near.size() < 3 || (target[near[0]] - p).squaredNorm() > reach_sq) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t i : near) mean += target[i];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t i : near) covariance += (target[i] - mean) * (target[i] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    // A line (one scan ring) has no plane to measure against.
    if (!(solver.eigenvalues()[1] >= 0.01 * solver.eigenvalues()[2])) continue;
    residuals.push_back(std::abs(solver.eigenvectors().col(0).dot(p - mean)));
  }
  return residuals;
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
}

ConvergenceEvidence convergence_evidence(const Cloud& source_base, const Cloud& target_base,
                                         const Eigen::Isometry3d& T_target_base_source_base,
                                         const Eigen::Isometry3d& T_base_source_init,
                                         const Eigen::Isometry3d& T_base_target_init, const ConvergenceSettings& s) {
  ConvergenceEvidence e;
  e.prior_chi2 = prior_chi2(T_target_base_source_base, T_base_source_init, T_base_target_init, s);
  std::vector<double> residuals = plane_residuals(source_base, target_base, T_target_base_source_base, s);
  e.plane_scored_points = residuals.size();
  e.plane_residual_median_m = std::numeric_limits<double>::quiet_NaN();
  e.plane_inlier_ratio = std::numeric_limits<double>::quiet_NaN();
  if (residuals.empty()) return e;
  const auto inliers =
      std::count_if(residuals.begin(), residuals.end(), [&](double r) { return r <= s.plane_inlier_distance_m; });
  e.plane_inlier_ratio = static_cast<double>(inliers) / static_cast<double>(residuals.size());
  const auto mid = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), mid, residuals.end());
  e.plane_residual_median_m = *mid;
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
  reason = "converged";
  return Verdict::kConverged;
}

}  // namespace granary::registration
