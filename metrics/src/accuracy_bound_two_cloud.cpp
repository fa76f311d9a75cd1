// The two-cloud bound: the correction x = [omega; tau] of the source, and per plane k a nuisance
// beta_k = [b1; b2; delta] that tilts its normal to n + b1 u + b2 v and moves its offset by delta
// (u, v spanning the plane). A return y of plane k has residual n . y + d; its derivative is
// a = [p x n; n] by x for a source return (zero for a target one) and g = [u . y; v . y; 1] by
// beta_k. Eliminating each beta_k leaves the information of x:
//   J = sum_k (A_k - B_k C_k^+ B_k^T),  A_k = sum_src a a^T / s^2,  B_k = sum_src a g^T / s^2,
//   C_k = sum_src g g^T / s^2 + sum_tgt g g^T / s^2.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>

#include "granary/metrics/accuracy_bound.hpp"

namespace granary::metrics {
namespace {

using Matrix3x6 = Eigen::Matrix<double, 3, 6>;

struct PlaneBlocks {
  Matrix6d A = Matrix6d::Zero();
  Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // of the plane's samples: conditions g
  std::size_t count = 0;
};

// Any unit pair spanning the plane of normal n.
void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d seed = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(seed).normalized();
  v = n.cross(u);
}

// The pseudo-inverse of a plane's 3x3 information: a plane seen by too few returns to fix its
// tilt leaves those returns nothing to say about x.
Eigen::Matrix3d pseudo_inverse(const Eigen::Matrix3d& C) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(C);
  const Eigen::Vector3d values = eigen.eigenvalues();
  const double tolerance = std::max(values.maxCoeff(), 0.0) * 1e-12;
  Eigen::Vector3d inverse = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (values[i] > tolerance) inverse[i] = 1.0 / values[i];
  }
  return eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

AccuracyBound two_cloud_accuracy_bound(const std::vector<BoundSample>& source, const std::vector<BoundSample>& target,
                                       const AccuracyBoundSettings& settings) {
  std::map<int, PlaneBlocks> planes;
  for (const auto* cloud : {&source, &target}) {
    for (const auto& s : *cloud) {
      if (s.plane < 0) continue;
      PlaneBlocks& p = planes[s.plane];
      p.normal = s.normal;
      p.centre += s.point_m;
      ++p.count;
    }
  }
  for (auto& [id, p] : planes) p.centre /= static_cast<double>(p.count);
  double sum_sq_range = 0.0;
  std::size_t used = 0;
  for (const auto* cloud : {&source, &target}) {
    const bool is_source = cloud == &source;
    for (const auto& s : *cloud) {
      const double sigma = normal_sigma_m(s, settings);
      if (s.plane < 0 || !(sigma > 0.0)) continue;
      PlaneBlocks& p = planes[s.plane];
      Eigen::Vector3d u, v;
      tangent_basis(p.normal, u, v);
      const Eigen::Vector3d y = s.point_m - p.centre;
      const Eigen::Vector3d g(u.dot(y), v.dot(y), 1.0);
      const double w = 1.0 / (sigma * sigma);
      p.C.noalias() += w * g * g.transpose();
      if (!is_source) continue;
      const Vector6d a = point_to_plane_jacobian(s.point_m, s.normal);
      p.A.noalias() += w * a * a.transpose();
      p.B.noalias() += w * a * g.transpose();
      sum_sq_range += s.point_m.squaredNorm();
      ++used;
    }
  }
  Matrix6d information = Matrix6d::Zero();
  for (const auto& [id, p] : planes) information.noalias() += p.A - p.B * pseudo_inverse(p.C) * p.B.transpose();
  information = 0.5 * (information + information.transpose());
  const double lever_arm =
      settings.lever_arm_m > 0.0 ? settings.lever_arm_m : (used ? std::sqrt(sum_sq_range / used) : 1.0);
  return bound_of_information(information, used, lever_arm, settings);
}

}  // namespace granary::metrics
