#include "granary/registration/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <tbb/parallel_for.h>

namespace granary::registration {
namespace {

Cloud::Ptr subset(const Cloud& cloud, const std::vector<int>& indices) {
  auto out = pcl::make_shared<Cloud>();
  out->reserve(indices.size());
  for (int i : indices) out->push_back(cloud[static_cast<std::size_t>(i)]);
  return out;
}

const SensorCloud& sensor_named(const std::vector<SensorCloud>& sensors, const std::string& name) {
  for (const auto& s : sensors) {
    if (s.name == name) return s;
  }
  throw PipelineError("no sensor named '" + name + "'");
}

// A result register_pair accepted gets the truth-free verdict of convergence.hpp; one it
// rejected (no finite transform, too few inliers) stays rejected.
void judge_result(const PreparedPair& pair, const SensorCloud& source, const SensorCloud& target,
                  const ConvergenceSettings& settings, RegistrationResult& result) {
  if (result.verdict != Verdict::kConverged) return;
  result.evidence = convergence_evidence(*pair.source_base, *pair.target_base, result.T_target_source,
                                         source.T_base_sensor_init, target.T_base_sensor_init, settings);
  std::string reason;
  result.verdict = judge(*result.evidence, settings, reason);
  result.converged = result.verdict == Verdict::kConverged;
  if (!result.converged) result.status = reason;
}

}  // namespace

std::string to_string(CropMode mode) {
  switch (mode) {
    case CropMode::kBoxes:
      return "boxes";
    case CropMode::kAuto:
      return "auto";
    case CropMode::kNone:
      return "none";
  }
  return "?";
}

void PipelineSettings::validate() const {
  if (reference.empty()) throw std::invalid_argument("reference: expected auto, by-density or a sensor name");
  if (!(voxel_leaf_m > 0.0) || !std::isfinite(voxel_leaf_m)) {
    throw std::invalid_argument("voxel_leaf_m: expected a positive size");
  }
  if (methods.empty()) throw std::invalid_argument("methods: expected at least one method");
  for (const auto& [name, box] : crop_boxes_base) {
    if (!(box.min_m.array() < box.max_m.array()).all()) {
      throw std::invalid_argument("crop_boxes." + name + ": expected min_m < max_m on every axis");
    }
  }
  if (!(min_overlap_ratio >= 0.0 && min_overlap_ratio < 1.0)) {
    throw std::invalid_argument("min_overlap_ratio: expected a share in [0, 1)");
  }
  footprint.validate();
  registration.validate();
}

std::vector<SensorFootprint> learn_footprints(const std::vector<SensorCloud>& sensors,
                                              const FootprintSettings& settings) {
  std::vector<SensorFootprint> footprints;
  for (const auto& s : sensors) footprints.push_back(SensorFootprint::from_cloud(*s.cloud, settings));
  return footprints;
}

std::vector<PairOverlap> measure_overlaps(const std::vector<SensorCloud>& sensors,
                                          const std::vector<SensorFootprint>& footprints) {
  std::vector<Cloud::Ptr> clouds_base;
  for (const auto& s : sensors) clouds_base.push_back(transformed(*s.cloud, s.T_base_sensor_init));
  std::vector<PairOverlap> overlaps;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    for (std::size_t j = i + 1; j < sensors.size(); ++j) {
      PairOverlap o{sensors[i].name, sensors[j].name, 0.0, 0.0};
      const auto share = [](std::size_t seen, std::size_t all) { return all ? double(seen) / double(all) : 0.0; };
      o.a_seen_by_b = share(points_seen_by(*clouds_base[i], footprints[j], sensors[j].T_base_sensor_init).size(),
                            clouds_base[i]->size());
      o.b_seen_by_a = share(points_seen_by(*clouds_base[j], footprints[i], sensors[i].T_base_sensor_init).size(),
                            clouds_base[j]->size());
      overlaps.push_back(o);
    }
  }
  return overlaps;
}

PreparedPair prepare_pair(const SensorCloud& source, const SensorCloud& target, const PipelineSettings& settings,
                          const SensorFootprint* source_footprint, const SensorFootprint* target_footprint) {
  PreparedPair pair;
  pair.source = source.name;
  pair.target = target.name;
  const std::string name = "pair " + source.name + " -> " + target.name;
  const Cloud::Ptr source_all = transformed(*source.cloud, source.T_base_sensor_init);
  const Cloud::Ptr target_all = transformed(*target.cloud, target.T_base_sensor_init);
  switch (settings.crop) {
    case CropMode::kBoxes: {
      // A box is the overlap of a pair whichever way round it is registered: under by-density the
      // sensor a box is keyed by can be the target.
      auto box = settings.crop_boxes_base.find(source.name);
      if (box == settings.crop_boxes_base.end()) box = settings.crop_boxes_base.find(target.name);
      if (box == settings.crop_boxes_base.end()) {
        throw PipelineError("pipeline.crop_boxes: " + name + ": crop is 'boxes' but there is no box '" +
                            source.name + "' or '" + target.name + "' (give one, or set pipeline.crop: auto)");
      }
      pair.source_kept = indices_inside(*source_all, box->second);
      pair.target_kept = indices_inside(*target_all, box->second);
      break;
    }
    case CropMode::kAuto: {
      const auto source_fp =
          source_footprint ? *source_footprint : SensorFootprint::from_cloud(*source.cloud, settings.footprint);
      const auto target_fp =
          target_footprint ? *target_footprint : SensorFootprint::from_cloud(*target.cloud, settings.footprint);
      pair.source_kept = points_seen_by(*source_all, target_fp, target.T_base_sensor_init);
      pair.target_kept = points_seen_by(*target_all, source_fp, source.T_base_sensor_init);
      break;
    }
    case CropMode::kNone:
      pair.source_kept.resize(source_all->size());
      std::iota(pair.source_kept.begin(), pair.source_kept.end(), 0);
      pair.target_kept.resize(target_all->size());
      std::iota(pair.target_kept.begin(), pair.target_kept.end(), 0);
      break;
  }
  pair.source_cropped_base = subset(*source_all, pair.source_kept);
  pair.target_cropped_base = subset(*target_all, pair.target_kept);
  pair.source_base = voxel_downsample(*pair.source_cropped_base, settings.voxel_leaf_m);
  pair.target_base = voxel_downsample(*pair.target_cropped_base, settings.voxel_leaf_m);
  if (std::find(settings.methods.begin(), settings.methods.end(), Method::kNdt) != settings.methods.end()) {
    check_voxel_cells(*pair.target_base, settings.registration.ndt_resolution_m,
                      "pipeline.registration.ndt_resolution_m");
  }
  for (const auto* side : {&pair.source_base, &pair.target_base}) {
    const std::string& who = side == &pair.source_base ? source.name : target.name;
    if ((*side)->size() < settings.min_points) {
      throw PipelineError("pipeline.min_points: " + name + ": cropping (" + to_string(settings.crop) +
                          ") and downsampling leave " + std::to_string((*side)->size()) + " points of '" + who +
                          "' (minimum " + std::to_string(settings.min_points) +
                          "; change pipeline.crop, its box, voxel_leaf_m or min_points)");
    }
  }
  return pair;
}

StarResult register_star(const std::vector<SensorCloud>& sensors, const PipelineSettings& settings,
                         const core::ProgressFn& progress) {
  settings.validate();
  StarResult star;
  const std::vector<SensorFootprint> footprints = learn_footprints(sensors, settings.footprint);
  star.overlaps = measure_overlaps(sensors, footprints);
  std::vector<SensorSummary> summaries;
  std::map<std::string, const SensorFootprint*> footprint_of;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    summaries.push_back({sensors[i].name, sensors[i].cloud->size(), footprints[i].density_per_sr()});
    footprint_of[sensors[i].name] = &footprints[i];
  }
  star.reference = choose_reference(settings.reference, summaries, star.overlaps, settings.min_overlap_ratio);
  star.edges = spanning_tree(star.reference.sensor, summaries, star.overlaps, settings.min_overlap_ratio);
  const SensorCloud& reference = sensor_named(sensors, star.reference.sensor);

  // Per method, the estimate of every sensor in the tree so far (the reference keeps its init).
  std::map<Method, std::map<std::string, Eigen::Isometry3d>> T_base_est;
  for (Method m : settings.methods) T_base_est[m][reference.name] = reference.T_base_sensor_init;

  for (const TreeEdge& edge : star.edges) {
    star.pairs.push_back(prepare_pair(sensor_named(sensors, edge.source), sensor_named(sensors, edge.target), settings,
                                      footprint_of.at(edge.source), footprint_of.at(edge.target)));
  }
  // Every pair and method is independent: run them at once, each into its own slot.
  const std::size_t methods = settings.methods.size();
  std::vector<RegistrationResult> results(star.edges.size() * methods);
  core::StageProgress registered(progress, "registrations", results.size());
  tbb::parallel_for(std::size_t{0}, results.size(), [&](std::size_t k) {
    const PreparedPair& pair = star.pairs[k / methods];
    results[k] = register_pair(settings.methods[k % methods], *pair.source_base, *pair.target_base,
                               Eigen::Isometry3d::Identity(), settings.registration, pair.native_models.get());
    judge_result(pair, sensor_named(sensors, pair.source), sensor_named(sensors, pair.target),
                 settings.registration.convergence, results[k]);
    registered.tick();
  });

  for (std::size_t e = 0; e < star.edges.size(); ++e) {
    const SensorCloud& source = sensor_named(sensors, star.edges[e].source);
    const SensorCloud& target = sensor_named(sensors, star.edges[e].target);
    const PreparedPair& pair = star.pairs[e];
    for (std::size_t m = 0; m < methods; ++m) {
      PairRegistration reg;
      reg.source = source.name;
      reg.target = target.name;
      reg.method = settings.methods[m];
      reg.reference = reference.name;
      reg.source_points = pair.source_base->size();
      reg.target_points = pair.target_base->size();
      reg.result = results[e * methods + m];
      // The method ran on the pair's base-frame clouds: its transform maps source_base onto
      // target_base, and through both initial extrinsics it is the sensor-frame pose.
      reg.T_target_base_source_base = reg.result.T_target_source;
      reg.T_target_source =
          target.T_base_sensor_init.inverse() * reg.T_target_base_source_base * source.T_base_sensor_init;
      reg.T_base_source = T_base_est[reg.method].at(target.name) * reg.T_target_source;
      reg.T_reference_source = reference.T_base_sensor_init.inverse() * reg.T_base_source;
      T_base_est[reg.method][source.name] = reg.T_base_source;
      star.registrations.push_back(reg);
    }
  }
  return star;
}

}  // namespace granary::registration
