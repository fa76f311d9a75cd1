// What a native registration needs of its two clouds alone, before any pose: their points, k-d
// trees, local surfaces (covariances or normals) and nearest-neighbour lists. Built once, it
// serves every registration of the same clouds with the same objective and neighbourhood
// settings: a run's and its fixed-point run's, which start from different poses.
#pragma once

#include <memory>
#include <mutex>

#include "granary/registration/kdtree.hpp"
#include "granary/registration/method.hpp"
#include "granary/registration/nearest_by_hint.hpp"
#include "granary/registration/point_covariances.hpp"

namespace granary::registration {

enum class NativeObjective { kGicp, kPointToPlane };

class NativeModel {
 public:
  NativeModel(NativeObjective objective, Points source, Points target, const RegistrationSettings& settings);
  NativeModel(const NativeModel&) = delete;  // the trees and lists refer to the points held here
  NativeModel& operator=(const NativeModel&) = delete;

  // True when a registration with these settings would build this same model.
  bool built_for(NativeObjective objective, const RegistrationSettings& settings) const;

  const NativeObjective objective;
  const Points source;
  const Points target;
  // As PCL's: point-to-plane ICP checks reciprocity by reciprocal_correspondences, GICP by
  // native.reciprocal.
  const bool reciprocal;
  const KdTree target_tree;
  const NearestByHint target_nearest;
  const std::unique_ptr<const KdTree> source_tree;  // GICP, or a reciprocal check
  const SurfaceModel source_surfaces;               // GICP only
  const SurfaceModel target_surfaces;

 private:
  int k_;  // the neighbourhood size the surfaces were estimated with
  NativeSettings native_;
};

// The native models of one pair of clouds, one per objective, built by the first registration
// that asks and shared by the later ones. Safe to ask from several threads. A model is handed
// out only for the clouds it was built from (their addresses and sizes) and for settings that
// would build it; otherwise a fresh one, not kept.
class NativeModelCache {
 public:
  std::shared_ptr<const NativeModel> model(NativeObjective objective, const Cloud& source, const Cloud& target,
                                           const RegistrationSettings& settings);

 private:
  struct Slot {
    std::mutex mutex;
    std::shared_ptr<const NativeModel> model;
    const Cloud* source = nullptr;
    const Cloud* target = nullptr;
    std::size_t source_size = 0, target_size = 0;
  };
  Slot slots_[2];  // by objective
};

}  // namespace granary::registration
