// The coarse start the paper's GNSS (UAV) or few-GCP (close range) orientation leaves: perturbed
// exterior orientations, interior and additional parameters from a free bundle adjustment on
// them, and the object points triangulated.
#pragma once

#include <cstdint>
#include <vector>

#include "granary/photo/network.hpp"
#include "granary/photo/triangulation.hpp"

namespace granary::photo {

// The errors of a coarse orientation: one datum error common to the whole network (a GCP survey's
// or a GNSS run's bias) and an error of each image's own.
struct CoarseSettings {
  double datum_position_sigma_m = 0.018;   // per axis, shared by every projection centre
  double datum_attitude_sigma_deg = 0.05;  // per axis, the network turned about its centroid
  double position_sigma_m = 0.01;          // per axis, of each projection centre
  double attitude_sigma_deg = 0.05;        // per axis, of each attitude
  Camera nominal;                          // the lens' nominal interior: the free adjustment's start
  double pixel_sigma_px = 0.5;
  std::uint64_t seed = 1;
};

// Defaults chosen to give the paper's coarse errors (docs/photo.md): GCP-level positions for
// close range, GNSS-level for the UAV.
CoarseSettings coarse_settings(const NetworkSettings& network);

// The tie points' estimates, one per tie point of the network (index for index).
struct NetworkEstimate {
  CameraSet cameras;
  std::vector<Eigen::Vector3d> points_m;
};

NetworkEstimate coarse_start(const Network& network, const CoarseSettings& settings);

// Each tie point's (or check point's) image points, of the point itself or of neighbour K.
std::vector<ImagePoint> image_points(const TiePoint& tie, int neighbour = -1);

}  // namespace granary::photo
