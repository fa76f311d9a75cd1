// Settings of the native registration engine (gicp_native, p2plane_native): its robust kernel,
// the neighbourhood of each point's covariance, and when it stops.
#pragma once

#include <string>

namespace granary::registration {

enum class RobustKernel { kNone, kHuber, kCauchy };
std::string to_string(RobustKernel kernel);  // "none", "huber", "cauchy"

// Which points shape a point's covariance (and so its normal). A 16-beam ring seen from a few
// metres is a line: the k nearest of a ring point often lie on its own ring alone.
enum class CovarianceNeighbourhood {
  kNearestK,  // the k nearest points (k = gicp_covariance_k, or normal_k for normals)
  kRadius,    // every point within covariance_radius_m, at least the k nearest
  // The k nearest, doubled until the neighbourhood is at least covariance_min_span_m wide across
  // its longest direction (sqrt of the middle eigenvalue), up to covariance_max_k: one ring's
  // points are as wide across as the range noise, two rings' as the ring spacing.
  kSpanning,
};
std::string to_string(CovarianceNeighbourhood neighbourhood);  // "k", "radius", "spanning"

struct NativeSettings {
  // A kernel weighs a second stage only, started where an unweighted first stage stopped: far
  // from the solution it would discount the correspondences that pull the estimate in.
  RobustKernel kernel = RobustKernel::kNone;
  // Where the kernel starts to down-weight: a Mahalanobis distance for GICP (unitless, since
  // the regularised covariances have unit in-plane eigenvalues), metres for point-to-plane.
  double kernel_width = 1.0;
  CovarianceNeighbourhood neighbourhood = CovarianceNeighbourhood::kNearestK;
  double covariance_radius_m = 0.5;
  double covariance_min_span_m = 0.05;  // kSpanning
  int covariance_max_k = 400;           // kSpanning
  // gicp_native's own k (0: gicp_covariance_k, shared with PCL's GICP, whose numbers stay the paper's).
  int covariance_k = 0;
  // A neighbourhood whose smallest covariance eigenvalue is above this share of the middle one
  // has no clear normal (a line, typically one ring of a sparse LiDAR): its point gets the
  // isotropic covariance I, which says nothing about a direction, instead of a plane around a
  // normal set by the range noise. 1: every neighbourhood is a plane (Segal et al.).
  double max_normal_ambiguity = 1.0;
  // Segal et al. 2009: each covariance's eigenvalues become (epsilon, 1, 1), a plane.
  double plane_epsilon = 1e-3;
  // Stop when an update turns less than this and moves less than that.
  double rotation_epsilon_rad = 1e-6;
  double translation_epsilon_m = 1e-6;
  // gicp_native: a correspondence (source i, target j) counts only if i is also j's nearest
  // source point (off, as PCL's GICP). p2plane_native follows reciprocal_correspondences, as
  // PCL's point-to-plane ICP does.
  bool reciprocal = false;

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

}  // namespace granary::registration
