#include "granary/metrics/accuracy_bound.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace granary::metrics {

Vector6d point_to_plane_jacobian(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  Vector6d a;
  a << point.cross(normal), normal;
  return a;
}

double normal_sigma_m(const BoundSample& s, const AccuracyBoundSettings& settings) {
  return s.range_sigma_m * std::max(std::abs(s.normal.dot(s.ray_direction)), settings.min_incidence_cos);
}

std::string axis_name(int k) {
  static const char* names[6] = {"rotation about x (roll)", "rotation about y (pitch)", "rotation about z (yaw)",
                                 "translation along x",     "translation along y",      "translation along z"};
  return (k >= 0 && k < 6) ? names[k] : "?";
}

AccuracyBound accuracy_bound(const std::vector<BoundSample>& samples, const AccuracyBoundSettings& settings) {
  if (samples.empty()) {
    AccuracyBound out;
    out.reason = "no samples on known planes";
    return out;
  }
  Matrix6d information = Matrix6d::Zero();
  double sum_sq_range = 0.0;
  for (const auto& s : samples) {
    const Vector6d a = point_to_plane_jacobian(s.point_m, s.normal);
    const double sigma = normal_sigma_m(s, settings);
    if (!(sigma > 0.0)) continue;
    information.noalias() += a * a.transpose() / (sigma * sigma);
    sum_sq_range += s.point_m.squaredNorm();
  }
  const double lever_arm = settings.lever_arm_m > 0.0 ? settings.lever_arm_m : std::sqrt(sum_sq_range / samples.size());
  return bound_of_information(information, samples.size(), lever_arm, settings);
}

AccuracyBound bound_of_information(const Matrix6d& information, std::size_t samples, double lever_arm_m,
                                   const AccuracyBoundSettings& settings) {
  AccuracyBound out;
  out.samples = samples;
  out.information = information;
  out.lever_arm_m = lever_arm_m > 0.0 ? lever_arm_m : settings.lever_arm_m;
  if (!(out.lever_arm_m > 0.0)) out.lever_arm_m = 1.0;
  if (samples == 0) {
    out.reason = "no samples on known planes";
    return out;
  }

  // Scaled information of [L omega; tau]: J_s = S^-1 J S^-1 with S = diag(L, L, L, 1, 1, 1).
  Vector6d inv_scale;
  inv_scale << Eigen::Vector3d::Constant(1.0 / out.lever_arm_m), Eigen::Vector3d::Ones();
  const Matrix6d scaled = inv_scale.asDiagonal() * out.information * inv_scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Matrix6d> solver(scaled);
  if (solver.info() != Eigen::Success || !solver.eigenvalues().allFinite()) {
    out.reason = "eigen-decomposition of the information failed";
    return out;
  }
  out.scaled_eigenvalues = solver.eigenvalues();
  const double largest = out.scaled_eigenvalues[5];
  if (!(largest > 0.0)) {
    out.reason = "the information is zero";
    return out;
  }
  for (int i = 0; i < 6; ++i) {
    const double ratio = std::max(out.scaled_eigenvalues[i], 0.0) / largest;
    if (ratio >= settings.degeneracy_ratio) break;
    WeakDirection w;
    w.direction = solver.eigenvectors().col(i);
    int dominant = 0;
    w.direction.cwiseAbs().maxCoeff(&dominant);
    if (w.direction[dominant] < 0) w.direction = -w.direction;
    w.axis = axis_name(dominant);
    w.information_ratio = ratio;
    std::ostringstream message;
    message << w.axis << " is " << (ratio < 1e-9 ? "unobservable" : "weakly observable") << " (information ratio "
            << ratio << ")";
    w.message = message.str();
    out.weak_directions.push_back(w);
  }
  // Singular within double precision: the bound of the weak axes is infinite.
  if (out.scaled_eigenvalues[0] <= largest * 1e-12) {
    out.reason = "singular information: " + out.weak_directions.front().message;
    return out;
  }
  Vector6d inverse_eigenvalues = out.scaled_eigenvalues.cwiseInverse();
  const Matrix6d scaled_covariance =
      solver.eigenvectors() * inverse_eigenvalues.asDiagonal() * solver.eigenvectors().transpose();
  const Vector6d std_scaled = scaled_covariance.diagonal().cwiseSqrt();
  out.rotation_std_rad = std_scaled.head<3>() / out.lever_arm_m;
  out.translation_std_m = std_scaled.tail<3>();
  out.valid = true;
  return out;
}

}  // namespace granary::metrics
