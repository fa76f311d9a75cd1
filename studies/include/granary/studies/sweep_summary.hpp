// What a study found: per cell, sensor and method the median, p90 and max of the pose errors, the
// success rate, the point-to-plane errors with their truth floor and the median time, as a
// table, CSV, Markdown and gnuplot PNGs.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "granary/studies/results_store.hpp"

namespace granary::studies {

// A result succeeds when its errors against truth are at most both: the default experiment's
// success thresholds (experiment.hpp). The convergence flag plays no part.
struct SuccessCriterion {
  double max_rotation_deg = 0.5;
  double max_translation_m = 0.05;
};

// A share with its 95% Wilson score interval (z = 1.96); NaN bounds for no trials.
struct Rate {
  std::size_t hits = 0;
  std::size_t trials = 0;
  double rate() const;
  double low() const;
  double high() const;
};

// The truth-free convergence flag as a classifier of success, per method over the whole study:
// precision = successes among the flagged, recall = flagged among the successes.
struct FlagAgreement {
  std::string method;
  Rate precision;
  Rate recall;
};

struct CellSummary {
  int cell = 0;
  std::string params;  // JSON of the swept fields
  std::string sensor;
  std::string method;
  std::size_t trials = 0;
  double rotation_median_deg = 0.0, rotation_p90_deg = 0.0, rotation_max_deg = 0.0;
  double translation_median_m = 0.0, translation_p90_m = 0.0, translation_max_m = 0.0;
  double point_to_plane_median_m = 0.0;  // the symmetric error (NaN: not computed)
  // From the trials' reports (NaN where they did not compute the point-to-plane error): the
  // paper's one-way error (source points on target planes), its truth floor (the truth's score
  // on the same points) and the excess over it (per trial, then the median), and the same floor
  // and excess of the symmetric error.
  double one_way_median_m = std::numeric_limits<double>::quiet_NaN();
  double one_way_truth_median_m = std::numeric_limits<double>::quiet_NaN();
  double one_way_excess_median_m = std::numeric_limits<double>::quiet_NaN();
  double point_to_plane_truth_median_m = std::numeric_limits<double>::quiet_NaN();
  double point_to_plane_excess_median_m = std::numeric_limits<double>::quiet_NaN();
  double success_rate = 0.0;
  Rate success;  // the same share with its interval
  double time_median_ms = 0.0;
};

struct SweepSummary {
  std::string name;
  std::size_t trials_total = 0;     // of the spec
  std::size_t trials_finished = 0;  // in the store
  std::size_t trials_failed = 0;    // stored with an error
  std::vector<std::string> swept_fields;
  std::vector<std::string> evaluation;  // the metrics the trials computed; empty for an older store
  std::vector<CellSummary> rows;
  std::vector<FlagAgreement> flags;  // per method
  FlagAgreement flags_pooled;        // all methods together ("all methods")
  bool partial() const { return trials_finished < trials_total; }
};

// Throws ConfigError when DIR holds no store or the store no finished trial.
SweepSummary summarize_sweep(const std::string& dir, const SuccessCriterion& success = {});

std::string summary_table(const SweepSummary& s);
std::string summary_csv(const SweepSummary& s);
std::string summary_markdown(const SweepSummary& s, const std::vector<std::string>& images);

// One PNG per swept numeric field and sensor: median rotation error and success rate vs the
// field, one line per method. Returns the files written; none when gnuplot is missing or nothing
// numeric was swept. Throws std::runtime_error naming the PNG when gnuplot cannot write one.
std::vector<std::string> plot_summary(const SweepSummary& s, const std::string& dir);

// p-quantile (0..1) by linear interpolation; NaN for no values.
double quantile(std::vector<double> values, double p);

}  // namespace granary::studies
