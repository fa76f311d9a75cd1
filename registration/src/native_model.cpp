#include "granary/registration/native_model.hpp"

#include "granary/registration/native_engine.hpp"

namespace granary::registration {
namespace {

int surface_k(NativeObjective objective, const RegistrationSettings& s) {
  const int gicp_k = s.native.covariance_k > 0 ? s.native.covariance_k : s.gicp_covariance_k;
  return objective == NativeObjective::kGicp ? gicp_k : s.normal_k;
}

bool reciprocal_for(NativeObjective objective, const RegistrationSettings& s) {
  return objective == NativeObjective::kPointToPlane ? s.reciprocal_correspondences : s.native.reciprocal;
}

// The native settings the surfaces depend on.
bool same_surfaces(const NativeSettings& a, const NativeSettings& b) {
  return a.neighbourhood == b.neighbourhood && a.covariance_radius_m == b.covariance_radius_m &&
         a.covariance_min_span_m == b.covariance_min_span_m && a.covariance_max_k == b.covariance_max_k &&
         a.max_normal_ambiguity == b.max_normal_ambiguity && a.plane_epsilon == b.plane_epsilon;
}

std::unique_ptr<const KdTree> source_tree_for(NativeObjective objective, bool reciprocal, const Points& source) {
  if (objective == NativeObjective::kGicp || reciprocal) return std::make_unique<const KdTree>(source);
  return nullptr;
}

}  // namespace

NativeModel::NativeModel(NativeObjective objective_, Points source_, Points target_,
                         const RegistrationSettings& settings)
    : objective(objective_),
      source(std::move(source_)),
      target(std::move(target_)),
      reciprocal(reciprocal_for(objective_, settings)),
      target_tree(target),
      target_nearest(target, target_tree),
      source_tree(source_tree_for(objective_, reciprocal, source)),
      source_surfaces(objective_ == NativeObjective::kGicp
                          ? estimate_surfaces(source, *source_tree, surface_k(objective_, settings), settings.native)
                          : SurfaceModel{}),
      target_surfaces(estimate_surfaces(target, target_tree, surface_k(objective_, settings), settings.native)),
      k_(surface_k(objective_, settings)),
      native_(settings.native) {}

bool NativeModel::built_for(NativeObjective objective_, const RegistrationSettings& settings) const {
  return objective == objective_ && k_ == surface_k(objective_, settings) &&
         reciprocal == reciprocal_for(objective_, settings) && same_surfaces(native_, settings.native);
}

std::shared_ptr<const NativeModel> NativeModelCache::model(NativeObjective objective, const Cloud& source,
                                                           const Cloud& target, const RegistrationSettings& settings) {
  Slot& slot = slots_[objective == NativeObjective::kGicp ? 0 : 1];
  const std::lock_guard<std::mutex> lock(slot.mutex);
  const bool same_clouds = slot.source == &source && slot.target == &target && slot.source_size == source.size() &&
                           slot.target_size == target.size();
  if (slot.model && same_clouds && slot.model->built_for(objective, settings)) return slot.model;
  auto fresh = std::make_shared<const NativeModel>(objective, to_points(source), to_points(target), settings);
  if (!slot.model) {
    slot.model = fresh;
    slot.source = &source;
    slot.target = &target;
    slot.source_size = source.size();
    slot.target_size = target.size();
  }
  return fresh;
}

}  // namespace granary::registration
