// Internal: the small formatting pieces every report writer shares.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "granary/metrics/point_to_plane.hpp"

namespace granary::experiment::detail {

// A JSON number, or null when it is not finite (JSON has no NaN).
inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The point-to-plane fields of a result (docs/report.md): the symmetric error and its two
// directions; source-to-target is the paper's one-way error.
inline void put_point_to_plane(nlohmann::json& r, const metrics::SymmetricPointToPlaneError& e) {
  r["point_to_plane_error_m"] = number_or_null(e.symmetric.mean_m);
  r["point_to_plane_median_m"] = number_or_null(e.symmetric.median_m);
  r["point_to_plane_rmse_m"] = number_or_null(e.symmetric.rmse_m);
  r["point_to_plane_source_to_target_m"] = number_or_null(e.source_to_target.mean_m);
  r["point_to_plane_target_to_source_m"] = number_or_null(e.target_to_source.mean_m);
  r["point_to_plane_scored_points"] = e.symmetric.scored_points;
  r["point_to_plane_not_planar_points"] = e.symmetric.not_planar_points;
}

// The same under the truth (the metric's floor) and each error's excess over it.
inline void put_point_to_plane_floor(nlohmann::json& r, const metrics::SymmetricPointToPlaneError& e,
                                     const metrics::SymmetricPointToPlaneError& truth) {
  r["point_to_plane_source_to_target_truth_m"] = number_or_null(truth.source_to_target.mean_m);
  r["point_to_plane_source_to_target_excess_m"] =
      number_or_null(e.source_to_target.mean_m - truth.source_to_target.mean_m);
  r["point_to_plane_truth_m"] = number_or_null(truth.symmetric.mean_m);
  r["point_to_plane_excess_m"] = number_or_null(e.symmetric.mean_m - truth.symmetric.mean_m);
}

// A right-aligned table cell; "n/a" when not finite.
inline std::string fixed_cell(double v, int width, int precision) {
  char buffer[64];
  if (std::isfinite(v))
    std::snprintf(buffer, sizeof buffer, "%*.*f", width, precision, v);
  else
    std::snprintf(buffer, sizeof buffer, "%*s", width, "n/a");
  return buffer;
}

inline std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace granary::experiment::detail
