// The native registration engine: GICP (Segal et al. 2009) and point-to-plane ICP solved by
// Levenberg-Marquardt on SE(3) with analytic Jacobians, nanoflann neighbours and TBB loops whose
// sums do not depend on the thread count. Works in double precision in the clouds' own frame.
#pragma once

#include <string>

#include "granary/registration/kdtree.hpp"
#include "granary/registration/method.hpp"
#include "granary/registration/native_model.hpp"
#include "granary/registration/se3.hpp"

namespace granary::registration {

struct NativeOutput {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  int iterations = 0;
  // Gauss-Newton Hessian sum_i w_i J_i^T M_i J_i at the solution, with the correspondences
  // found there (rotation-first tangent, right perturbation of T_target_source).
  Matrix6d hessian = Matrix6d::Zero();
  std::size_t correspondences = 0;  // at the solution
  bool stopped_on_update = false;   // the update fell below the epsilons
  bool stopped_on_cycle = false;    // it returned to a pose of a few steps before (else: the cap or no descent)
};

Points to_points(const Cloud& cloud);

// Throws std::runtime_error when fewer than 6 correspondences remain: the pose is then
// unobservable. MODEL must have been built for SETTINGS (NativeModel::built_for).
NativeOutput align_native(const NativeModel& model, const Eigen::Isometry3d& T_target_source_init,
                          const RegistrationSettings& settings);
// The same with a model of its own.
NativeOutput align_native(NativeObjective objective, const Points& source, const Points& target,
                          const Eigen::Isometry3d& T_target_source_init, const RegistrationSettings& settings);

}  // namespace granary::registration
