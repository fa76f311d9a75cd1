// The best accuracy a pair's geometry allows: the Fisher information of a 6-DoF rigid correction
// under point-to-plane alignment with range noise, its Cramer-Rao bound per axis, and a warning
// naming the weak direction when the information is near-degenerate (docs/metrics.md).
//
// Parameterisation (rotation first): the correction x = [omega; tau] moves a point p of frame F
// to Exp(omega) p + tau, both in F. The residual of a point on a plane n . y + d = 0 is
// r = n . (Exp(omega) p + tau) + d, so dr/dx at x = 0 is a = [p x n; n]. With the points in the
// source sensor's frame, x is the error E = T_gt^-1 T_est of docs/conventions.md to first order.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace granary::metrics {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct BoundSample {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();         // in frame F
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         // true surface normal, unit, in F
  Eigen::Vector3d ray_direction = Eigen::Vector3d::UnitX();  // unit, from the sensor to the point
  double range_sigma_m = 0.02;                               // std of the range noise along the ray
  int plane = -1;  // the surface's plane id: samples of one id share the nuisance plane of the two-cloud bound
};

struct AccuracyBoundSettings {
  // The range noise seen along the normal is sigma |n . d|. This floors |n . d|: 0 is the
  // simulator's model exactly (noise along the ray only, no footprint), so the bound stays below
  // every estimator; a positive floor models a footprint smeared along the surface at grazing
  // incidence, which the simulation does not have.
  double min_incidence_cos = 0.0;
  // A direction is near-degenerate when its (scaled) information is below this share of the
  // strongest direction's, i.e. its std is more than ~30 times the best-constrained one's.
  double degeneracy_ratio = 1e-3;
  // Rotation is made comparable with translation by the lever arm L (metres): an angle omega
  // moves points by about L omega. 0 takes the RMS distance of the points from F's origin.
  double lever_arm_m = 0.0;
};

struct WeakDirection {
  std::string axis;          // "translation along x", "rotation about z (yaw)", ...
  double information_ratio;  // scaled eigenvalue / largest scaled eigenvalue
  Vector6d direction;        // unit eigenvector of the scaled information, [omega*L; tau]
  std::string message;       // "translation along x is unobservable"
};

struct AccuracyBound {
  bool valid = false;  // false: no samples or singular information; `reason` says which
  std::string reason;
  std::size_t samples = 0;
  Matrix6d information = Matrix6d::Zero();                             // J = sum a a^T / sigma_n^2, in [omega; tau]
  Eigen::Vector3d rotation_std_rad = Eigen::Vector3d::Constant(-1.0);  // sqrt diag J^-1; -1 if invalid
  Eigen::Vector3d translation_std_m = Eigen::Vector3d::Constant(-1.0);
  double lever_arm_m = 0.0;
  Vector6d scaled_eigenvalues = Vector6d::Zero();  // ascending
  std::vector<WeakDirection> weak_directions;      // near-degenerate directions, weakest first
};

// Residual derivative of one sample: a = [p x n; n].
Vector6d point_to_plane_jacobian(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

// The normal-direction noise of a sample under the incidence floor.
double normal_sigma_m(const BoundSample& sample, const AccuracyBoundSettings& settings);

// The bound with the source's returns on exactly known planes.
AccuracyBound accuracy_bound(const std::vector<BoundSample>& samples, const AccuracyBoundSettings& settings);

// The bound of two noisy clouds (accuracy_bound_two_cloud.cpp): both clouds' returns carry range
// noise and every plane's normal and offset are unknown (nuisance parameters fitted from both),
// so the information of the correction is each plane's Schur complement. All samples in frame F
// (the target's moved there by the truth); a sample without a plane id is not used.
AccuracyBound two_cloud_accuracy_bound(const std::vector<BoundSample>& source, const std::vector<BoundSample>& target,
                                       const AccuracyBoundSettings& settings);

// The bound of a Fisher information of [omega; tau] from `samples` returns: its per-axis std,
// eigen-analysis and weak directions. lever_arm_m 0: the settings' (or 1 m if that is 0 too).
AccuracyBound bound_of_information(const Matrix6d& information, std::size_t samples, double lever_arm_m,
                                   const AccuracyBoundSettings& settings);

// Name of axis k of [omega; tau]: "rotation about x (roll)", ..., "translation along z".
std::string axis_name(int k);

}  // namespace granary::metrics
