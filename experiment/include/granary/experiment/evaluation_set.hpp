// Which metrics a run computes besides the pose errors of its registrations. `granary run`
// computes them all; a study only those its spec's `evaluation:` names (docs/studies.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace granary::experiment {

struct EvaluationSet {
  bool point_to_plane = true;      // each result's symmetric point-to-plane error
  bool accuracy_bound = true;      // each pair's Cramer-Rao bound and the results' bound ratios
  bool planar_consistency = true;  // each pair's truth and RANSAC plane fits
  bool map_quality = true;         // the merged map under every set of extrinsics
  bool fixed_point = true;         // every method again from the truth: how far it walks away

  bool full() const { return point_to_plane && accuracy_bound && planar_consistency && map_quality && fixed_point; }
  // "pose" first, then the computed metrics in the order above.
  std::vector<std::string> names() const;
};

// Every metric a name can switch on, "pose" first: what `evaluation:` accepts.
const std::vector<std::string>& evaluation_names();

// The set named by `names`; nullopt with `problem` set when a name is unknown or "pose" is
// missing (the pose errors are what every results row holds).
std::optional<EvaluationSet> evaluation_set_of(const std::vector<std::string>& names, std::string& problem);

}  // namespace granary::experiment
