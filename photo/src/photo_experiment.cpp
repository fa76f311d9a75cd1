#include "granary/photo/photo_experiment.hpp"

#include <algorithm>
#include <cmath>

#include "granary/sim/embree_scene.hpp"

namespace granary::photo {

void derive_settings(PhotoExperiment* e) {
  const NetworkSettings& n = e->network;
  e->coarse = coarse_settings(n);
  const double noise_m = e->scan.range_noise_m;
  e->scan = reference_scan_settings(n);
  e->scan.range_noise_m = noise_m;
  FineSettings& f = e->fine;
  f.pixel_sigma_px = std::max(n.pixel_noise_px, 0.1);
  f.residual_limit_px = std::max(5.0 * n.pixel_noise_px, 1.0);
  f.plane_fit.max_radius_m = n.preset == NetworkPreset::kUav ? 1.5 : 0.1;
  // Pure range noise fits with an RMS near its sigma; twice that is an edge or a corner.
  f.plane_fit.max_rms_m = 2.0 * noise_m + 2e-4;
  f.plane_sigma_m = std::max(noise_m, 1e-3) / std::sqrt(static_cast<double>(f.plane_fit.neighbours));
  f.distance_stop_m = 0.1 * f.plane_sigma_m;
}

PhotoExperiment photo_experiment(NetworkPreset preset, std::uint64_t seed) {
  PhotoExperiment e;
  e.network = preset_settings(preset);
  e.network.seed = seed;
  derive_settings(&e);
  return e;
}

PhotoOutcome run_photo(const PhotoExperiment& e, const scenes::Scene& scene) {
  const sim::RayCaster caster(scene);
  PhotoOutcome out;
  out.network = simulate_network(e.network, caster, scene);
  const CloudPlanes cloud(simulate_reference_scan(e.scan, caster));
  out.cloud_points = cloud.size();
  out.coarse = coarse_start(out.network, e.coarse);
  out.fine = fine_registration(out.network, cloud, out.coarse, e.fine);
  out.camera_covariance = camera_covariance(out.network, out.fine, e.fine);
  return out;
}

}  // namespace granary::photo
