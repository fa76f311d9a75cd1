// Bias against spread: per cell, pair, method and axis (x, y, z, roll, pitch, yaw) of a study,
// the mean signed error with its 95% interval, the standard deviation and the RMS, both of the
// estimate and of the fixed-point test (each method started at the truth), from the trials' reports.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "granary/studies/results_store.hpp"

namespace granary::studies {

struct AxisStats {
  std::size_t n = 0;
  double mean = 0.0;
  double ci95 = 0.0;  // half-width of the 95% interval of the mean (Student's t)
  double std = 0.0;   // sample standard deviation
  double rms = 0.0;
};

struct AxisBiasRow {
  int cell = 0;
  std::string params;  // JSON of the swept fields
  std::string sensor;
  std::string target;
  std::string method;
  std::string of;  // "estimate" or "fixed_point"
  // x, y, z (m), roll, pitch, yaw (deg): E = T_gt^-1 * T_est in the source's frame.
  std::array<AxisStats, 6> axes;
  // The pair's accuracy bound per axis (its std, mean over the trials), same units; NaN when
  // the trials did not compute it. mean / bound and std / bound split the ratio to the bound
  // into bias and spread.
  std::array<double, 6> bound;
};

// Names of the six axes with their units: "x_m", ..., "yaw_deg".
const std::array<const char*, 6>& axis_names();

// Every row of the store's finished trials; fixed_point rows where the trials computed it.
std::vector<AxisBiasRow> axis_bias(const ResultsStore& store);

AxisStats axis_stats(const std::vector<double>& values);

std::string axis_bias_csv(const std::vector<AxisBiasRow>& rows);
// Per row: mean +- 95% / std / RMS of every axis, x, y, z in mm; then bias and spread over the bound.
std::string axis_bias_markdown(const std::string& name, const std::vector<AxisBiasRow>& rows);

}  // namespace granary::studies
