#include "granary/experiment/evaluation_set.hpp"

#include <algorithm>

namespace granary::experiment {

const std::vector<std::string>& evaluation_names() {
  static const std::vector<std::string> names = {
      "pose", "point_to_plane", "accuracy_bound", "planar_consistency", "map_quality", "fixed_point"};
  return names;
}

std::vector<std::string> EvaluationSet::names() const {
  std::vector<std::string> out = {"pose"};
  if (point_to_plane) out.push_back("point_to_plane");
  if (accuracy_bound) out.push_back("accuracy_bound");
  if (planar_consistency) out.push_back("planar_consistency");
  if (map_quality) out.push_back("map_quality");
  if (fixed_point) out.push_back("fixed_point");
  return out;
}

std::optional<EvaluationSet> evaluation_set_of(const std::vector<std::string>& names, std::string& problem) {
  const auto& known = evaluation_names();
  for (const auto& n : names) {
    if (std::find(known.begin(), known.end(), n) == known.end()) {
      problem = "unknown metric '" + n + "'";
      return std::nullopt;
    }
  }
  const auto has = [&names](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  if (!has("pose")) {
    problem = "the list must hold 'pose' (every results row holds the pose errors)";
    return std::nullopt;
  }
  EvaluationSet s;
  s.point_to_plane = has("point_to_plane");
  s.accuracy_bound = has("accuracy_bound");
  s.planar_consistency = has("planar_consistency");
  s.map_quality = has("map_quality");
  s.fixed_point = has("fixed_point");
  return s;
}

}  // namespace granary::experiment
