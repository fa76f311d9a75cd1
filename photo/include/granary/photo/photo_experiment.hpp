// One imagery-network experiment: the network, its coarse start, the reference scan and the fine
// registration's settings, composed from one preset, and the run that ties them together.
#pragma once

#include <string>

#include "granary/photo/fine_registration.hpp"
#include "granary/photo/network_covariance.hpp"
#include "granary/photo/reference_cloud.hpp"
#include "granary/scenes/scene.hpp"

namespace granary::photo {

struct PhotoExperiment {
  std::string scene = "warehouse-equipment";  // a preset name, a scene YAML or a mesh
  NetworkSettings network;
  CoarseSettings coarse;
  ReferenceScanSettings scan;
  FineSettings fine;
};

// The preset's experiment, every component's settings derived from the network's (seeds, noise).
PhotoExperiment photo_experiment(NetworkPreset preset, std::uint64_t seed = 1);
// Re-derives the coarse, scan and fine settings after the network's settings changed.
void derive_settings(PhotoExperiment* experiment);

struct PhotoOutcome {
  Network network;
  NetworkEstimate coarse;
  FineResult fine;
  CameraCovariance camera_covariance;  // of the fine cameras
  std::size_t cloud_points = 0;
};

PhotoOutcome run_photo(const PhotoExperiment& experiment, const scenes::Scene& scene);

}  // namespace granary::photo
