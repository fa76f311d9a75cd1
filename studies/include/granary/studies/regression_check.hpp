// Regression gates: compare a run's report.json (or a sweep's summary) with a baseline of
// per-metric limits, and list every metric that regressed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granary::studies {

// One limit of a baseline. For a report: the result row of `sensor` and `method`; for a photo
// report (granary photo), no sensor or method and `metric` a field's dotted path
// ("fine.total_xyz_px.rmse"); for a sweep:
// the summary row of `sensor`, `method` and `cell` (every cell when cell < 0), `metric` then
// naming a summary column (rotation_median_deg, success_rate, ...).
struct BaselineCheck {
  std::string sensor;
  std::string method;
  int cell = -1;
  std::string metric;
  double value = 0.0;             // the baseline's value
  double tolerance = 0.0;         // how far it may move in the bad direction
  bool higher_is_better = false;  // success_rate, inlier_ratio; errors and times are lower-better
};

struct Regression {
  std::string what;  // "front gicp rotation_error_deg"
  double value = 0.0;
  double baseline = 0.0;
  double tolerance = 0.0;
  std::string message;  // one line: what, value, baseline, tolerance
};

// Throws ConfigError naming the file and field.
std::vector<BaselineCheck> load_baseline(const std::string& path);

// "" when TARGET holds finished results: a run's complete report and files, or a sweep's store
// with every trial of its spec. Else one line naming the file and what is missing. A store that
// is not one is a ConfigError.
std::string unfinished_problem(const std::string& target);

// A report.json file (a LiDAR run's or a photo run's), a directory holding report.json, or a
// sweep directory (results.sqlite). A check that does not fit the target is a ConfigError.
std::vector<Regression> check_against_baseline(const std::string& report_or_dir,
                                               const std::vector<BaselineCheck>& checks);

}  // namespace granary::studies
