// The rig in one common frame over a study: per cell, frame, sensor and method the errors of the
// estimated T_frame_sensor against truth (the reports' rig_errors), and for the whole rig in that
// frame its worst sensor and whether every sensor succeeded.
#pragma once

#include <string>
#include <vector>

#include "granary/studies/results_store.hpp"
#include "granary/studies/sweep_summary.hpp"

namespace granary::studies {

// The sensor name of a whole-rig row.
inline const char* const kWholeRig = "all";

struct RigCellSummary {
  int cell = 0;
  std::string params;  // JSON of the swept fields
  std::string frame;
  std::string sensor;  // or kWholeRig: per trial the worst sensor's errors, success when all succeed
  std::string method;
  int pairs_min = 0;  // registrations composed between frame and sensor, over the trials
  int pairs_max = 0;
  std::size_t trials = 0;
  double rotation_median_deg = 0.0, rotation_p90_deg = 0.0;
  double translation_median_m = 0.0, translation_p90_m = 0.0;
  Rate success;
};

// In cell, frame, method, sensor order (the whole rig first); empty when no report holds rig_errors.
std::vector<RigCellSummary> rig_summary(const ResultsStore& store, const SuccessCriterion& success = {});

std::string rig_summary_csv(const std::vector<RigCellSummary>& rows);
std::string rig_summary_markdown(const std::string& name, const std::vector<RigCellSummary>& rows);

}  // namespace granary::studies
