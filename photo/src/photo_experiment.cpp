#include "granary/photo/photo_experiment.hpp"

#include <algorithm>
#include <cmath>

#include "granary/core/random.hpp"
#include "granary/sim/embree_scene.hpp"

namespace granary::photo {

std::string to_string(ReferenceSource source) { return source == ReferenceSource::kRig ? "rig" : "scanner"; }

double reference_noise_m(const PhotoExperiment& e) {
  if (e.reference == ReferenceSource::kScanner) return e.scan.range_noise_m;
  return rig_range_sigma_m(e.rig_reference.rig, e.network.distance_max_m);
}

void derive_settings(PhotoExperiment* e) {
  const NetworkSettings& n = e->network;
  e->coarse = coarse_settings(n);
  const double scan_noise_m = e->scan.range_noise_m;
  e->scan = reference_scan_settings(n);
  e->scan.range_noise_m = scan_noise_m;
  e->rig_reference.seed = core::derive_seed(n.seed, core::stream_id("photo.rig_reference"));
  const double noise_m = reference_noise_m(*e);
  FineSettings& f = e->fine;
  f.pixel_sigma_px = std::max(n.pixel_noise_px, 0.1);
  f.residual_limit_px = std::max(5.0 * n.pixel_noise_px, 1.0);
  // Pure range noise fits with an RMS near its sigma; twice that is an edge or a corner.
  f.plane_fit.max_rms_m = 2.0 * noise_m + 2e-4;
  // A patch whose narrower spread is within the noise is a line of points (a LiDAR ring), its
  // normal undetermined; and a disc of radius r spreads r/2 across, so the radius allowed is at
  // least 8 sigmas. The 1.5 and the 8 were chosen on seeds 1000-1004 (docs/photo.md, "The LiDAR
  // rig as the reference"); the survey scan's presets keep their radius.
  f.plane_fit.min_span_m = 1.5 * noise_m;
  f.plane_fit.max_radius_m = std::max(n.preset == NetworkPreset::kUav ? 1.5 : 0.1, 8.0 * noise_m);
  f.plane_sigma_m = std::max(noise_m, 1e-3) / std::sqrt(static_cast<double>(f.plane_fit.neighbours));
  f.distance_stop_m = 0.1 * f.plane_sigma_m;
}

PhotoExperiment photo_experiment(NetworkPreset preset, std::uint64_t seed) {
  PhotoExperiment e;
  e.network = preset_settings(preset);
  e.network.seed = seed;
  e.rig_reference.T_world_base = rig_stations(e.network);
  derive_settings(&e);
  return e;
}

PhotoOutcome run_photo(const PhotoExperiment& e, const scenes::Scene& scene) {
  const sim::RayCaster caster(scene);
  PhotoOutcome out;
  out.network = simulate_network(e.network, caster, scene);
  const CloudPlanes cloud(e.reference == ReferenceSource::kRig ? simulate_rig_reference(e.rig_reference, caster, scene)
                                                                : simulate_reference_scan(e.scan, caster));
  out.cloud_points = cloud.size();
  out.reference = to_string(e.reference);
  if (e.reference == ReferenceSource::kRig) {
    out.reference_extrinsics = e.rig_reference.extrinsics_source;
    out.reference_rig = e.rig_reference.rig_source;
  }
  out.coarse = coarse_start(out.network, e.coarse);
  out.fine = fine_registration(out.network, cloud, out.coarse, e.fine);
  out.camera_covariance = camera_covariance(out.network, out.fine, e.fine);
  return out;
}

}  // namespace granary::photo
