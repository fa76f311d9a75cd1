// Fine registration of an imagery network to a reference cloud (Eslami & Saadatseresht 2021):
// tie points pulled onto planes fitted to their nearest cloud points inside a bundle adjustment
// of EOPs, IOPs, APs and tie points, the datum coming from the cloud alone.
#pragma once

#include <string>
#include <vector>

#include "granary/photo/cloud_planes.hpp"
#include "granary/photo/coarse_start.hpp"

namespace ceres {
class Problem;
}

namespace granary::photo {

struct FineSettings {
  PlaneFitSettings plane_fit;
  double normal_limit_deg = 15.0;  // tie plane against cloud plane: beyond it a tie point is gross
  double residual_limit_px = 2.5;  // an image residual beyond it (5 sigma of 0.5 px) marks a gross tie point
  double pixel_sigma_px = 0.5;
  double plane_sigma_m = 0.0011;       // 5 mm range noise over 20 neighbours
  double huber_sigmas = 3.0;           // the robust loss bends beyond this many sigmas
  double correction_rmse_stop = 0.01;  // the paper's threshold, on the object corrections in GSD
  double distance_stop_m = 0.0;        // stop when the mean tie-point-to-plane distance is below it
  int max_rounds = 10;
  int max_iterations = 100;  // of each bundle adjustment
  // Round 0's adjustment starts from the coarse start with the gross mismatches still in, and
  // under the robust loss its last steps creep (a linear tail, docs/benchmarks.md); the residual
  // test after it needs the network near, not at, its minimum, and round 1 adjusts again.
  int first_round_iterations = 10;
  int threads = 1;
};

enum class Removal { kKept = 0, kNormal = 1, kResidual = 2 };

struct FineResult {
  NetworkEstimate estimate;
  std::vector<Removal> removed;  // per tie point
  std::vector<LocalPlane> planes;  // per tie point, of the last round (invalid: no plane equation)
  int rounds = 0;
  int solver_iterations = 0;  // summed over the rounds' bundle adjustments
  bool converged = false;
  std::string reason;
  int planes_used = 0;
  double mean_plane_distance_m = 0.0;
  double image_rmse_px = 0.0;            // per coordinate, kept observations
  double predicted_image_rmse_px = 0.0;  // sigma * sqrt(redundancy / observations)
};

// The paper's step 4: false when the tie plane's normal and the cloud plane's differ by more than
// the limit.
bool passes_normal_test(const Eigen::Vector3d& tie_plane_normal, const LocalPlane& cloud_plane, double limit_deg);

// The tie plane's normal from the neighbours' triangulation through CAMERAS at POINT.
bool tie_plane_normal(const CameraSet& cameras, const TiePoint& tie, const Eigen::Vector3d& point,
                      Eigen::Vector3d* normal);

struct AdjustmentSize {
  int observations = 0;  // image points (two equations each)
  int planes = 0;
  int unknowns = 0;
  int iterations = 0;  // of the solver, when it ran
};

// Step 4's observation equations into PROBLEM: collinearity of every kept tie point's image
// points and point-on-plane for those with a valid plane; parameters are E's blocks.
AdjustmentSize add_fine_residuals(const Network& network, const std::vector<LocalPlane>& planes,
                                  const std::vector<Removal>& removed, const FineSettings& settings,
                                  NetworkEstimate* e, ceres::Problem* problem);

// Per tie point: kept and with a valid cloud plane, the point-on-plane equations a round adds.
std::vector<bool> planes_in_use(const std::vector<LocalPlane>& planes, const std::vector<Removal>& removed);

// True when a round would use the planes of two rounds before and not those of the last: a few
// tie points' planes then come and go in turn (a point without its plane moves along its depth,
// which brings its plane back), the corrections never fall below the threshold, and the loop
// stops, not converged, instead of running to the round limit.
bool planes_alternate(const std::vector<bool>& two_back, const std::vector<bool>& one_back,
                      const std::vector<bool>& now);

FineResult fine_registration(const Network& network, const CloudPlanes& cloud, const NetworkEstimate& start,
                             const FineSettings& settings);

}  // namespace granary::photo
