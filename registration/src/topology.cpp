#include "granary/registration/topology.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "granary/registration/pipeline.hpp"

namespace granary::registration {
namespace {

double overlap_of(const std::vector<PairOverlap>& overlaps, const std::string& a, const std::string& b) {
  for (const auto& o : overlaps) {
    if ((o.a == a && o.b == b) || (o.a == b && o.b == a)) return o.ratio();
  }
  return 0.0;
}

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

ReferenceChoice choose_reference(const std::string& rule, const std::vector<SensorSummary>& sensors,
                                 const std::vector<PairOverlap>& overlaps, double min_overlap_ratio) {
  if (sensors.empty()) throw PipelineError("reference: the rig has no sensors");
  ReferenceChoice choice;
  if (rule == kReferenceAuto) {
    choice.rule = "auto";
    int best_count = -1;
    double best_sum = -1.0;
    std::string partners;
    for (const auto& s : sensors) {
      int count = 0;
      double sum = 0.0;
      std::string list;
      for (const auto& other : sensors) {
        if (other.name == s.name) continue;
        const double r = overlap_of(overlaps, s.name, other.name);
        if (r >= min_overlap_ratio) {
          ++count;
          sum += r;
          list += (list.empty() ? "" : ", ") + other.name + " " + fixed(r, 2);
        }
      }
      if (count > best_count || (count == best_count && sum > best_sum)) {
        best_count = count;
        best_sum = sum;
        choice.sensor = s.name;
        partners = list;
      }
    }
    choice.reason = "'" + choice.sensor + "' overlaps " + std::to_string(best_count) + " of the other " +
                    std::to_string(sensors.size() - 1) + " sensors by at least " + fixed(min_overlap_ratio, 2) +
                    (partners.empty() ? "" : " (" + partners + ")") +
                    ", the most of any sensor: the reference is chosen by overlap";
  } else if (rule == kReferenceByDensity) {
    choice.rule = "by-density";
    const auto densest = std::max_element(sensors.begin(), sensors.end(), [](const auto& l, const auto& r) {
      return l.density_per_sr < r.density_per_sr;
    });
    choice.sensor = densest->name;
    choice.reason = "'" + choice.sensor + "' has the densest cloud (" + fixed(densest->density_per_sr, 0) +
                    " points per steradian)";
  } else {
    choice.rule = "named";
    const bool known = std::any_of(sensors.begin(), sensors.end(), [&](const auto& s) { return s.name == rule; });
    if (!known) {
      throw PipelineError("reference: expected auto, by-density or a sensor of the rig, got '" + rule + "'");
    }
    choice.sensor = rule;
    choice.reason = "'" + rule + "' is named as the reference";
  }
  return choice;
}

std::vector<TreeEdge> spanning_tree(const std::string& reference, const std::vector<SensorSummary>& sensors,
                                    const std::vector<PairOverlap>& overlaps, double min_overlap_ratio) {
  std::vector<std::string> frontier = {reference};
  std::map<std::string, bool> in_tree = {{reference, true}};
  std::vector<TreeEdge> edges;
  while (!frontier.empty()) {
    // Attach every sensor adjacent to this layer to its best-overlapping parent in the layer.
    std::vector<std::string> next;
    for (const auto& s : sensors) {
      if (in_tree[s.name]) continue;
      TreeEdge best{s.name, "", 0.0};
      for (const auto& parent : frontier) {
        const double r = overlap_of(overlaps, s.name, parent);
        if (r >= min_overlap_ratio && r > best.overlap_ratio) best = {s.name, parent, r};
      }
      if (!best.target.empty()) {
        edges.push_back(best);
        next.push_back(s.name);
      }
    }
    for (const auto& n : next) in_tree[n] = true;
    frontier = std::move(next);
  }
  for (const auto& s : sensors) {
    if (in_tree[s.name]) continue;
    std::string best_other;
    double best = 0.0;
    for (const auto& other : sensors) {
      if (other.name == s.name) continue;
      const double r = overlap_of(overlaps, s.name, other.name);
      if (r >= best) {
        best = r;
        best_other = other.name;
      }
    }
    throw PipelineError("pipeline.min_overlap_ratio: sensor '" + s.name +
                        "' overlaps no sensor connected to the reference '" + reference + "' (largest overlap ratio " +
                        fixed(best, 3) + " with '" + best_other + "', minimum " + fixed(min_overlap_ratio, 3) +
                        "; move or turn the sensor, or lower the ratio)");
  }
  return edges;
}

}  // namespace granary::registration
