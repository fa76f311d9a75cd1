// Pairwise rigid registration behind one interface: PCL ICP, point-to-plane ICP, NDT and GICP,
// and the native engine's GICP and point-to-plane ICP, each returning the same result type. Convergence is judged from
// the result (finite transform, enough inliers), never from PCL's hasConverged(), which is also true at the iteration
// cap.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "granary/registration/cloud.hpp"
#include "granary/registration/convergence.hpp"
#include "granary/registration/native_settings.hpp"
#include "granary/registration/se3.hpp"

namespace granary::registration {

// The first four are PCL's, as in the paper; the last two are the native engine (native_engine.hpp).
enum class Method { kIcp, kPointToPlaneIcp, kNdt, kGicp, kGicpNative, kPointToPlaneNative };

std::string to_string(Method method);     // "icp", "p2plane_icp", "ndt", "gicp", "gicp_native", "p2plane_native"
std::string display_name(Method method);  // "ICP", "Point-to-Plane ICP", ...
std::optional<Method> method_from_string(const std::string& name);
std::vector<Method> all_methods();

// Defaults: the parameter table of Wu et al. 2026 where it gives one.
struct RegistrationSettings {
  double max_correspondence_distance_m = 1.5;  // paper
  int max_iterations = 50;                     // paper
  double transformation_epsilon = 1e-10;       // paper
  double euclidean_fitness_epsilon = 0.01;     // paper (relative MSE change for PCL's ICP)
  bool reciprocal_correspondences = true;      // paper; used by ICP and both point-to-plane ICPs
  int normal_k = 30;                           // paper's k; normals of point-to-plane ICP
  int gicp_covariance_k = 30;                  // the paper's k; PCL's default of 20 takes the neighbours of a
                                               // sparse LiDAR's points from one scan ring, a line, and biases GICP
  // The paper gives none. Chosen by experiments/sweeps/ndt_resolution.yaml on tuning seeds
  // 1000-1019 (docs/registration.md#ndt-cell-size); at 1 m (PCL's example) most cells of a
  // sparse cloud hold one ring, a line, and NDT fails from the default initial error.
  double ndt_resolution_m = 1.5;
  double ndt_step_size_m = 0.1;
  double min_inlier_ratio = 0.3;    // below this share of source points within max correspondence
                                    // distance of the target, the result is not converged
  NativeSettings native;            // gicp_native and p2plane_native only
  ConvergenceSettings convergence;  // the verdict the pipeline gives each result

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;  // verdict == kConverged
  Verdict verdict = Verdict::kNotConverged;
  std::string status;  // why: "converged", "too few inliers", "correction beyond the initial-error prior", ...
  int iterations = 0;
  double fitness_m2 = 0.0;     // mean squared distance of inlier correspondences
  double inlier_rmse_m = 0.0;  // sqrt of fitness_m2
  double inlier_ratio = 0.0;   // share of source points within max correspondence distance
  double time_ms = 0.0;        // wall time of the method (including its normals/covariances)
  // The native engine's Gauss-Newton Hessian at the solution (rotation-first tangent, right
  // perturbation of T_target_source, se3.hpp), for bounds and degeneracy; none for PCL's methods.
  std::optional<Matrix6d> hessian;
  // What the pipeline's verdict rests on (convergence.hpp); absent for a bare register_pair.
  std::optional<ConvergenceEvidence> evidence;
};

class NativeModelCache;

// Registers source onto target starting from T_target_source_init. Never throws for numerical
// trouble: a failed registration is a result with converged = false. The native methods take
// their clouds' trees and surfaces from NATIVE_MODELS when given (the same pair's registrations
// from other poses build them once; native_model.hpp).
RegistrationResult register_pair(Method method, const Cloud& source, const Cloud& target,
                                 const Eigen::Isometry3d& T_target_source_init, const RegistrationSettings& settings,
                                 NativeModelCache* native_models = nullptr);

}  // namespace granary::registration
