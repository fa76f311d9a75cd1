#include "granary/studies/regression_check.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/experiment/run_completeness.hpp"
#include "granary/studies/photo_summary.hpp"
#include "granary/studies/results_store.hpp"
#include "granary/studies/sweep_summary.hpp"

namespace granary::studies {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

double summary_metric(const CellSummary& c, const std::string& metric, bool& known) {
  known = true;
  if (metric == "rotation_median_deg") return c.rotation_median_deg;
  if (metric == "rotation_p90_deg") return c.rotation_p90_deg;
  if (metric == "rotation_max_deg") return c.rotation_max_deg;
  if (metric == "translation_median_m") return c.translation_median_m;
  if (metric == "translation_p90_m") return c.translation_p90_m;
  if (metric == "translation_max_m") return c.translation_max_m;
  if (metric == "point_to_plane_median_m") return c.point_to_plane_median_m;
  if (metric == "one_way_median_m") return c.one_way_median_m;
  if (metric == "one_way_excess_median_m") return c.one_way_excess_median_m;
  if (metric == "point_to_plane_excess_median_m") return c.point_to_plane_excess_median_m;
  if (metric == "success_rate") return c.success_rate;
  if (metric == "time_median_ms") return c.time_median_ms;
  known = false;
  return 0.0;
}

void compare(const BaselineCheck& c, const std::string& what, double value, std::vector<Regression>& out) {
  const bool finite = std::isfinite(value);
  const bool bad = !finite || (c.higher_is_better ? value < c.value - c.tolerance : value > c.value + c.tolerance);
  if (!bad) return;
  Regression r{what, value, c.value, c.tolerance, ""};
  r.message = what + ": " + (finite ? num(value) : std::string("not a number")) + (c.higher_is_better ? " < " : " > ") +
              "baseline " + num(c.value) + (c.higher_is_better ? " - " : " + ") + "tolerance " + num(c.tolerance);
  out.push_back(r);
}

double number_of(const nlohmann::json& v) {
  return v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.is_number() ? v.get<double>() : NAN;
}

// A photo report has one result, not rows: each check names a field by its dotted path
// ("fine.total_xyz_px.rmse", "gross_errors.recall").
void check_photo_report(const nlohmann::json& report, const std::string& file, const std::vector<BaselineCheck>& checks,
                        std::vector<Regression>& out) {
  for (const auto& c : checks) {
    if (!c.sensor.empty())
      throw core::ConfigError(file, 0, c.sensor + " " + c.method,
                              "a photo report has no sensors or methods: name its field by path alone");
    const double value = photo_report_number(report, c.metric);
    if (std::isnan(value)) {
      out.push_back({c.metric, NAN, c.value, c.tolerance, c.metric + ": missing from the report, or not a number"});
      continue;
    }
    compare(c, c.metric, value, out);
  }
}

// A photo study's summary rows, each check on every cell or on its `cell`; no sensor or method.
void check_photo_sweep(const std::vector<PhotoCellSummary>& rows, const std::string& target,
                       const std::vector<BaselineCheck>& checks, std::vector<Regression>& out) {
  for (const auto& c : checks) {
    if (!c.sensor.empty())
      throw core::ConfigError(target, 0, c.sensor + " " + c.method,
                              "a photo study has no sensors or methods: name a summary column alone");
    bool matched = false;
    for (const auto& row : rows) {
      if (c.cell >= 0 && row.cell != c.cell) continue;
      bool known = false;
      const double v = photo_metric(row, c.metric, known);
      if (!known)
        throw core::ConfigError(target, 0, c.metric,
                                "expected a photo summary column (fine_total_rmse_px_median, check_ratio_pooled, ...)");
      matched = true;
      compare(c, "cell " + std::to_string(row.cell) + " " + c.metric, v, out);
    }
    if (!matched) out.push_back({c.metric, NAN, c.value, c.tolerance, c.metric + ": missing from the study"});
  }
}

}  // namespace

std::vector<BaselineCheck> load_baseline(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::ConfigError(path, 0, "", "cannot open the baseline");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::ConfigError(path, 0, "", std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("checks") || !j["checks"].is_array() || j["checks"].empty()) {
    throw core::ConfigError(path, 0, "checks",
                            "expected a non-empty list of {sensor, method, metric, value, tolerance}");
  }
  std::vector<BaselineCheck> checks;
  for (std::size_t i = 0; i < j["checks"].size(); ++i) {
    const auto& c = j["checks"][i];
    const std::string field = "checks[" + std::to_string(i) + "]";
    BaselineCheck b;
    try {
      // Both or neither: a check without them names a field of a photo report by its path.
      if (c.contains("sensor") || c.contains("method")) {
        b.sensor = c.at("sensor").get<std::string>();
        b.method = c.at("method").get<std::string>();
      }
      b.metric = c.at("metric").get<std::string>();
      b.value = c.at("value").get<double>();
      b.tolerance = c.at("tolerance").get<double>();
      b.cell = c.value("cell", -1);
      b.higher_is_better = c.value("higher_is_better", false);
    } catch (const nlohmann::json::exception&) {
      throw core::ConfigError(path, 0, field,
                              "expected sensor, method, metric (strings), value and tolerance (numbers)");
    }
    if (b.metric.empty()) throw core::ConfigError(path, 0, field + ".metric", "expected a metric's name");
    if (!(b.tolerance >= 0.0)) throw core::ConfigError(path, 0, field + ".tolerance", "expected a non-negative number");
    checks.push_back(b);
  }
  return checks;
}

namespace {

bool is_sweep_dir(const fs::path& p) {
  return fs::is_directory(p) && fs::exists(p / "results.sqlite") && !fs::exists(p / "report.json");
}

}  // namespace

std::string unfinished_problem(const std::string& target) {
  if (!is_sweep_dir(target)) return experiment::incomplete_run_problem(target);
  const SweepSummary s = summarize_sweep(target);
  if (!s.partial()) return "";
  return (fs::path(target) / "results.sqlite").string() + ": holds " + std::to_string(s.trials_finished) + " of " +
         std::to_string(s.trials_total) + " trials: the sweep did not complete (resume it, or merge its shards)";
}

std::vector<Regression> check_against_baseline(const std::string& target, const std::vector<BaselineCheck>& checks) {
  std::vector<Regression> out;
  const fs::path p(target);
  if (is_sweep_dir(p)) {
    const ResultsStore store((p / "results.sqlite").string(), StoreAccess::kReadOnly);
    if (is_photo_store(store)) {
      check_photo_sweep(photo_summary(store), target, checks, out);
      return out;
    }
    const SweepSummary s = summarize_sweep(target);
    for (const auto& c : checks) {
      if (c.sensor.empty())
        throw core::ConfigError(target, 0, c.metric, "a sweep's checks name a sensor and a method");
      bool matched = false;
      for (const auto& row : s.rows) {
        if (row.sensor != c.sensor || row.method != c.method || (c.cell >= 0 && row.cell != c.cell)) continue;
        bool known = false;
        const double v = summary_metric(row, c.metric, known);
        if (!known)
          throw core::ConfigError(target, 0, c.metric,
                                  "expected a summary metric (rotation_median_deg, success_rate, ...)");
        matched = true;
        compare(c, c.sensor + " " + c.method + " cell " + std::to_string(row.cell) + " " + c.metric, v, out);
      }
      if (!matched)
        out.push_back({c.sensor + " " + c.method + " " + c.metric, NAN, c.value, c.tolerance,
                       c.sensor + " " + c.method + " " + c.metric + ": missing from the sweep"});
    }
    return out;
  }
  const fs::path report_path = fs::is_directory(p) ? p / "report.json" : p;
  std::ifstream in(report_path);
  if (!in) throw core::ConfigError(report_path.string(), 0, "", "cannot open the report (or a sweep directory)");
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::ConfigError(report_path.string(), 0, "", std::string("invalid JSON: ") + e.what());
  }
  if (report.is_object() && report.value("kind", "") == "photo") {
    check_photo_report(report, report_path.string(), checks, out);
    return out;
  }
  if (!report.contains("results") || !report["results"].is_array()) {
    throw core::ConfigError(report_path.string(), 0, "results", "expected a granary report with results");
  }
  for (const auto& c : checks) {
    if (c.sensor.empty())
      throw core::ConfigError(report_path.string(), 0, c.metric,
                              "a check without sensor and method is for a photo report; this is a LiDAR run's");
    const nlohmann::json* row = nullptr;
    for (const auto& r : report["results"]) {
      if (r.value("sensor", "") == c.sensor && r.value("method", "") == c.method) row = &r;
    }
    const std::string what = c.sensor + " " + c.method + " " + c.metric;
    if (row == nullptr || !row->contains(c.metric)) {
      out.push_back({what, NAN, c.value, c.tolerance, what + ": missing from the report"});
      continue;
    }
    compare(c, what, number_of((*row)[c.metric]), out);
  }
  return out;
}

}  // namespace granary::studies
