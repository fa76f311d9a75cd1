#include "granary/metrics/cloud_evaluation.hpp"

#include <stdexcept>

#include "granary/registration/preprocess.hpp"

namespace granary::metrics {
namespace {

const Eigen::Isometry3d& extrinsic_of(const std::map<std::string, Eigen::Isometry3d>& extrinsics,
                                      const std::string& sensor, const std::string& what) {
  const auto it = extrinsics.find(sensor);
  if (it == extrinsics.end()) throw std::invalid_argument(what + " has no extrinsic for sensor '" + sensor + "'");
  return it->second;
}

registration::Cloud::Ptr merge(const std::vector<NamedCloud>& clouds, const std::vector<Eigen::Isometry3d>& T_ref,
                               std::vector<int>* sensor_index) {
  auto out = pcl::make_shared<registration::Cloud>();
  for (std::size_t s = 0; s < clouds.size(); ++s) {
    const auto moved = registration::transformed(*clouds[s].cloud, T_ref[s]);
    *out += *moved;
    if (sensor_index != nullptr) sensor_index->insert(sensor_index->end(), moved->size(), static_cast<int>(s));
  }
  return out;
}

}  // namespace

CloudEvaluation evaluate_clouds(const std::vector<NamedCloud>& clouds,
                                const std::map<std::string, Eigen::Isometry3d>& est, const std::string& reference,
                                const std::map<std::string, Eigen::Isometry3d>* gt,
                                const CloudEvaluationSettings& settings) {
  CloudEvaluation out;
  out.reference = reference;
  const NamedCloud* ref = nullptr;
  for (const auto& c : clouds) {
    if (c.name == reference) ref = &c;
  }
  if (ref == nullptr) throw std::invalid_argument("the reference '" + reference + "' is not among the clouds");
  const Eigen::Isometry3d T_base_ref = extrinsic_of(est, reference, "the extrinsics");
  const auto ref_down = registration::voxel_downsample(*ref->cloud, settings.voxel_leaf_m);

  std::vector<Eigen::Isometry3d> T_ref_est;
  std::vector<Eigen::Isometry3d> T_ref_gt;
  for (const auto& c : clouds) {
    T_ref_est.push_back(T_base_ref.inverse() * extrinsic_of(est, c.name, "the extrinsics"));
    if (gt != nullptr) {
      T_ref_gt.push_back(extrinsic_of(*gt, reference, "the truth").inverse() * extrinsic_of(*gt, c.name, "the truth"));
    }
  }
  for (std::size_t s = 0; s < clouds.size(); ++s) {
    if (clouds[s].name == reference) continue;
    SensorEvaluation e;
    e.sensor = clouds[s].name;
    e.target = reference;
    e.T_target_source_est = T_ref_est[s];
    const auto source = registration::transformed(
        *registration::voxel_downsample(*clouds[s].cloud, settings.voxel_leaf_m), e.T_target_source_est);
    const auto source_surface = registration::transformed(*clouds[s].cloud, e.T_target_source_est);
    e.point_to_plane =
        symmetric_point_to_plane_error(*source, *source_surface, *ref_down, *ref->cloud, settings.point_to_plane);
    e.planes = planar_consistency_ransac(*source, *ref_down, settings.planar_consistency);
    if (gt != nullptr) {
      e.T_target_source_gt = T_ref_gt[s];
      e.error = pose_error(T_ref_gt[s], e.T_target_source_est);
    }
    out.sensors.push_back(e);
  }
  out.merged = merge(clouds, T_ref_est, &out.merged_sensor_index);
  out.map_estimated = map_quality(*out.merged, settings.map_quality);
  if (gt != nullptr) out.map_truth = map_quality(*merge(clouds, T_ref_gt, nullptr), settings.map_quality);
  return out;
}

}  // namespace granary::metrics
