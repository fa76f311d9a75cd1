// The registration flow of Wu et al. 2026 over a rig: bring each cloud into the base frame with
// its coarse extrinsic, measure every pair's overlap, choose the reference, crop both clouds of a
// pair to their overlap region (the paper's boxes or the automatic region), voxel-downsample, and
// register every sensor to the reference (a star; through an intermediate where a sensor does not
// overlap the reference).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "granary/core/progress.hpp"
#include "granary/registration/cloud.hpp"
#include "granary/registration/method.hpp"
#include "granary/registration/native_model.hpp"
#include "granary/registration/overlap.hpp"
#include "granary/registration/preprocess.hpp"
#include "granary/registration/topology.hpp"

namespace granary::registration {

// Bad pipeline input that names the pair or sensor (for example a crop that leaves too few
// points). The command line reports it as an input error.
class PipelineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How a pair's clouds are cut down to the region both sensors see.
enum class CropMode {
  kBoxes,  // the pair's box from crop_boxes_base (keyed by the source sensor), as in the paper
  kAuto,   // the points of each cloud inside the other sensor's footprint (overlap.hpp)
  kNone,
};
std::string to_string(CropMode mode);  // "boxes", "auto", "none"

struct PipelineSettings {
  // The star's centre: "auto" (by overlap), "by-density", or a sensor name.
  std::string reference = kReferenceAuto;
  CropMode crop = CropMode::kAuto;
  // Overlap box of each source sensor's pair, in the base frame (the paper's crop ranges).
  std::map<std::string, CropBox> crop_boxes_base;
  FootprintSettings footprint;
  double min_overlap_ratio = 0.05;  // a pair overlapping less is no edge of the overlap graph
  double voxel_leaf_m = 0.1;        // paper
  std::size_t min_points = 100;     // per cloud of a pair, after cropping and downsampling
  std::vector<Method> methods = all_methods();
  RegistrationSettings registration;

  void validate() const;
};

struct SensorCloud {
  std::string name;
  Cloud::ConstPtr cloud;  // in the sensor's own frame
  Eigen::Isometry3d T_base_sensor_init = Eigen::Isometry3d::Identity();
};

// A pair after preprocessing, both clouds in the base frame through the initial extrinsics.
struct PreparedPair {
  std::string source;
  std::string target;
  Cloud::Ptr source_base;          // cropped and downsampled
  Cloud::Ptr target_base;          // cropped and downsampled
  Cloud::Ptr source_cropped_base;  // cropped, full resolution (for evaluation)
  Cloud::Ptr target_cropped_base;  // cropped, full resolution (for evaluation)
  // Which points of each sensor's cloud the crop kept (ascending; the order of *_cropped_base),
  // so that the evaluation scores the region that was registered.
  std::vector<int> source_kept;
  std::vector<int> target_kept;
  // The native methods' trees and surfaces of source_base and target_base, shared by the
  // registrations of this pair (a run's and its fixed-point run's). Copies of the pair share it.
  std::shared_ptr<NativeModelCache> native_models = std::make_shared<NativeModelCache>();
};

struct PairRegistration {
  std::string source;
  std::string target;
  Method method = Method::kGicp;
  RegistrationResult result;  // the method's outcome on the pair's base-frame clouds
  // The method's correction: maps PreparedPair::source_base (the source's cloud in the base frame
  // through its initial extrinsic) onto target_base (result.T_target_source, named by its frames).
  Eigen::Isometry3d T_target_base_source_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();  // sensor frames
  Eigen::Isometry3d T_base_source = Eigen::Isometry3d::Identity();    // estimate
  // The estimate relative to the reference: T_target_source when target is the reference,
  // composed along the tree otherwise.
  std::string reference;
  Eigen::Isometry3d T_reference_source = Eigen::Isometry3d::Identity();
  std::size_t source_points = 0;
  std::size_t target_points = 0;
};

struct StarResult {
  ReferenceChoice reference;
  std::vector<PairOverlap> overlaps;            // every pair of sensors, under the coarse extrinsics
  std::vector<TreeEdge> edges;                  // source -> target, breadth-first from the reference
  std::vector<PreparedPair> pairs;              // one per edge
  std::vector<PairRegistration> registrations;  // edges x methods, edge-major
};

// Each sensor's footprint, learnt from its own cloud (overlap.hpp).
std::vector<SensorFootprint> learn_footprints(const std::vector<SensorCloud>& sensors,
                                              const FootprintSettings& settings);

// The overlap of every pair of sensors; footprints[i] belongs to sensors[i].
std::vector<PairOverlap> measure_overlaps(const std::vector<SensorCloud>& sensors,
                                          const std::vector<SensorFootprint>& footprints);

// The footprints are needed by crop: auto only; learnt here when not given.
PreparedPair prepare_pair(const SensorCloud& source, const SensorCloud& target, const PipelineSettings& settings,
                          const SensorFootprint* source_footprint = nullptr,
                          const SensorFootprint* target_footprint = nullptr);

// Chooses the reference, registers every other sensor to it with every method (through the
// spanning tree where needed). The reference keeps its initial extrinsic: LiDAR-to-LiDAR
// registration cannot observe it. Throws PipelineError for input that cannot be registered
// (an unknown reference, a sensor that overlaps nothing, a crop that leaves too few points).
// `progress` hears of each finished registration (stage "registrations").
StarResult register_star(const std::vector<SensorCloud>& sensors, const PipelineSettings& settings,
                         const core::ProgressFn& progress = {});

}  // namespace granary::registration
