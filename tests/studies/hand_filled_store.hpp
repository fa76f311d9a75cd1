// A sweep directory whose results store the test fills by hand with known numbers: the store,
// the summaries and the regression check are tested without running a simulation.
#pragma once

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../temp_path.hpp"
#include "granary/studies/results_store.hpp"

namespace granary::testing {

// A metric a trial could not compute, as the store keeps it.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One registration of a trial, as a report's `results` row holds it.
struct HandResult {
  std::string sensor;
  std::string method;
  bool converged = true;
  double rotation_error_deg = 0.0;
  double translation_error_m = 0.0;
  double point_to_plane_error_m = 0.0;
  double time_ms = 0.0;
  // The paper's one-way error and the truth's scores on the same points (one-way, symmetric);
  // NaN: the trial did not compute the point-to-plane error, and the report has no such fields.
  double one_way_m = kNaN;
  double one_way_truth_m = kNaN;
  double truth_m = kNaN;
};

// A report.json holding these rows only (target "top", as in the default rig).
inline nlohmann::json report_of(const std::vector<HandResult>& rows) {
  nlohmann::json results = nlohmann::json::array();
  for (const auto& r : rows) {
    results.push_back({{"sensor", r.sensor},
                       {"target", "top"},
                       {"pair_kind", "sparse-dense"},
                       {"method", r.method},
                       {"converged", r.converged},
                       {"rotation_error_deg", r.rotation_error_deg},
                       {"translation_error_m", r.translation_error_m},
                       {"point_to_plane_error_m", r.point_to_plane_error_m},
                       {"time_ms", r.time_ms}});
    if (!std::isnan(r.one_way_m)) {
      auto& row = results.back();
      row["point_to_plane_source_to_target_m"] = r.one_way_m;
      row["point_to_plane_source_to_target_truth_m"] = r.one_way_truth_m;
      row["point_to_plane_source_to_target_excess_m"] = r.one_way_m - r.one_way_truth_m;
      row["point_to_plane_truth_m"] = r.truth_m;
      row["point_to_plane_excess_m"] = r.point_to_plane_error_m - r.truth_m;
    }
  }
  return {{"results", results}};
}

inline studies::StoredTrial ok_trial(int cell, std::uint64_t seed, const std::string& params) {
  studies::StoredTrial t;
  t.trial = "c" + std::to_string(cell) + "-s" + std::to_string(seed);
  t.cell = cell;
  t.seed = seed;
  t.params = params;
  t.status = "ok";
  t.wall_ms = 1.0;
  return t;
}

inline studies::StoredTrial failed_trial(int cell, std::uint64_t seed, const std::string& params,
                                         const std::string& error) {
  studies::StoredTrial t = ok_trial(cell, seed, params);
  t.status = "error";
  t.error = error;
  return t;
}

// A scratch sweep directory, removed with the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& stem = "granary_studies") : dir_(unique_temp_path(stem)) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() { std::filesystem::remove_all(dir_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string dir() const { return dir_.string(); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string store() const { return file("results.sqlite"); }

 private:
  std::filesystem::path dir_;
};

}  // namespace granary::testing
