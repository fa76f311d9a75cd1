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
};

struct AccuracyBoundSettings {
  // The range noise seen along the normal is sigma |n . d|; at grazing incidence that tends to
  // zero, which would give a grazing point almost infinite weight although its footprint is
  // smeared along the surface. |n . d| is floored at this value (75.5 deg incidence).
  double min_incidence_cos = 0.25;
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

AccuracyBound accuracy_bound(const std::vector<BoundSample>& samples, const AccuracyBoundSettings& settings);

// Name of axis k of [omega; tau]: "rotation about x (roll)", ..., "translation along z".
std::string axis_name(int k);

}  // namespace granary::metrics
