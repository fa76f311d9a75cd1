// One imagery-network experiment: the network, its coarse start, the reference scan and the fine
// registration's settings, composed from one preset, and the run that ties them together.
#pragma once

#include <string>

#include "granary/photo/fine_registration.hpp"
#include "granary/photo/network_covariance.hpp"
#include "granary/photo/reference_cloud.hpp"
#include "granary/photo/rig_reference.hpp"
#include "granary/scenes/scene.hpp"

namespace granary::photo {

// What the network is registered to: the presets' surveying scanner, or the LiDAR rig's merged
// scans (at the truth or at the extrinsics being judged).
enum class ReferenceSource { kScanner, kRig };
std::string to_string(ReferenceSource source);

struct PhotoExperiment {
  std::string scene = "warehouse-equipment";  // a preset name, a scene YAML or a mesh
  NetworkSettings network;
  CoarseSettings coarse;
  ReferenceSource reference = ReferenceSource::kScanner;
  ReferenceScanSettings scan;        // reference: scanner
  RigReferenceSettings rig_reference;  // reference: rig
  FineSettings fine;
};

// The range-noise sigma of the reference, which the plane fits are set from.
double reference_noise_m(const PhotoExperiment& experiment);

// The preset's experiment, every component's settings derived from the network's (seeds, noise).
PhotoExperiment photo_experiment(NetworkPreset preset, std::uint64_t seed = 1);
// Re-derives the coarse, reference and fine settings after the network's settings changed (the
// reference's source, noise, extrinsics and stations are kept).
void derive_settings(PhotoExperiment* experiment);

struct PhotoOutcome {
  Network network;
  NetworkEstimate coarse;
  FineResult fine;
  CameraCovariance camera_covariance;  // of the fine cameras
  std::size_t cloud_points = 0;
  std::string reference = "scanner";       // to_string(ReferenceSource)
  std::string reference_extrinsics = "truth";  // the rig's merge: "truth" or the extrinsics file
  std::string reference_rig = "default";       // the rig's: "default" or the experiment file it came from
};

PhotoOutcome run_photo(const PhotoExperiment& experiment, const scenes::Scene& scene);

}  // namespace granary::photo
