// The scores of one imagery-network run against its truth: the paper's tables (coarse and fine
// check-point errors in pixels, total and range) and what the paper could not measure.
#pragma once

#include <string>
#include <vector>

#include "granary/photo/photo_experiment.hpp"

namespace granary::photo {

struct ErrorStats {
  double max = 0.0, mean = 0.0, rmse = 0.0;
};

struct PoseErrors {
  double position_max_m = 0.0, position_rmse_m = 0.0;
  double attitude_max_rad = 0.0, attitude_rmse_rad = 0.0;
};

struct PhotoReport {
  std::string preset;
  int images = 0, tie_points = 0, check_points = 0;
  std::size_t cloud_points = 0;
  std::string reference = "scanner", reference_extrinsics = "truth", reference_rig = "default";  // PhotoOutcome's
  double gsd_m = 0.0;
  // Check points triangulated through the network, error to truth in ground samples ("pixels",
  // each point's own, at its mean distance from its images): total is the 3D error, range its
  // component along the mean viewing direction.
  ErrorStats coarse_total_px, coarse_range_px, fine_total_px, fine_range_px;
  PoseErrors coarse_eop, fine_eop;      // against the true T_world_camera
  double check_rmse_m = 0.0;  // fine, 3D
  // Predicted by the check points' covariance: image noise through the adjusted cameras plus the
  // cameras' own covariance from the fine adjustment (network_covariance.hpp); and the first part
  // alone, as if the cameras were exact.
  double check_predicted_rmse_m = 0.0, check_predicted_exact_cameras_rmse_m = 0.0;
  bool camera_covariance_valid = false;
  // The fine EOPs' standard errors from the same covariance, RMS over the images.
  double eop_predicted_position_rmse_m = 0.0, eop_predicted_attitude_rmse_rad = 0.0;
  double image_rmse_px = 0.0, predicted_image_rmse_px = 0.0;
  int gross_injected = 0, gross_removed = 0, gross_true_positives = 0;
  int removed_by_normal = 0, removed_by_residual = 0;
  double gross_precision = 1.0, gross_recall = 1.0;
  int rounds = 0;
  bool converged = false;
  std::string reason;
  std::vector<std::string> pictures;  // the PNG files written beside the report, by their names
};

PhotoReport make_report(const PhotoOutcome& outcome);
PoseErrors pose_errors(const Network& network, const CameraSet& cameras);

std::string report_json(const PhotoReport& report);
// The paper's tables (coarse and fine, total and range) beside its own numbers, and the rest.
std::string report_markdown(const PhotoReport& report);

}  // namespace granary::photo
