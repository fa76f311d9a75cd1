// A truth-free verdict on one pairwise registration: converged, not converged, or unknown. It
// needs no truth, so `granary register` gives the same verdict as `granary run`
// (docs/metrics.md#convergence-verdict).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>

#include "granary/core/units.hpp"
#include "granary/registration/cloud.hpp"

namespace granary::registration {

enum class Verdict { kConverged, kNotConverged, kUnknown };
std::string to_string(Verdict verdict);  // "converged", "not converged", "unknown"

struct ConvergenceSettings {
  // Each sensor's initial error, per axis (an experiment's initial_error); 0 leaves the prior
  // test out. The correction of a pair is judged against the relative error of two such sensors.
  double prior_rotation_sigma_rad = 0.0;
  double prior_translation_sigma_m = 0.0;
  double max_prior_chi2 = 22.458;  // the chi-square quantile, 6 degrees of freedom, p = 0.999
  // The surface test: at least min_plane_inlier_ratio of the registered source points (those with
  // a planar neighbourhood of plane_k target points, the nearest within plane_reach_m) lie within
  // plane_inlier_distance_m of that plane. The distance was chosen on tuning seeds 1000-1019 of
  // the paper's regime (docs/metrics.md#convergence-verdict); it sits just above the residual
  // that range noise alone leaves in the default rig, so a noisier rig needs its own.
  int plane_k = 20;
  double plane_reach_m = 0.5;
  double plane_inlier_distance_m = 0.019;
  double min_plane_inlier_ratio = 0.5;  // the median residual
  std::size_t min_scored_points = 50;   // fewer scored points: the verdict is unknown
  // The refinement test: the minimum of the symmetric point-to-plane objective on those planes
  // lies within this of the result. The default rig's success thresholds, so that the flag
  // asks what success asks, without truth; `granary run` sets them from evaluation.success_*.
  double max_refine_rotation_rad = core::deg_to_rad(0.5);
  double max_refine_translation_m = 0.05;

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct ConvergenceEvidence {
  double prior_chi2 = 0.0;  // NaN without a prior
  double plane_inlier_ratio = 0.0;
  double plane_residual_median_m = 0.0;  // NaN when nothing was scored
  std::size_t plane_scored_points = 0;
  // How far the symmetric point-to-plane minimum on the result's planes lies from the result, as
  // a change of T_target_source; NaN when too little was scored or a direction is not held.
  double refine_rotation_rad = 0.0;
  double refine_translation_m = 0.0;
};

// The evidence of a correction T_target_base_source_base (both clouds in the base frame through
// their initial extrinsics; the sensors' origins there from T_base_*_init).
ConvergenceEvidence convergence_evidence(const Cloud& source_base, const Cloud& target_base,
                                         const Eigen::Isometry3d& T_target_base_source_base,
                                         const Eigen::Isometry3d& T_base_source_init,
                                         const Eigen::Isometry3d& T_base_target_init,
                                         const ConvergenceSettings& settings);

// The verdict the evidence supports, and why (one phrase).
Verdict judge(const ConvergenceEvidence& evidence, const ConvergenceSettings& settings, std::string& reason);

}  // namespace granary::registration
