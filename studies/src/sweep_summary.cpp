#include "granary/studies/sweep_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/number_text.hpp"
#include "granary/core/png_image.hpp"

namespace granary::studies {
namespace {

namespace fs = std::filesystem;

std::string num(double v, int precision) { return core::fixed_text(v, precision); }

std::string params_text(const std::string& params) {
  const auto j = nlohmann::json::parse(params, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.empty()) return "(base)";
  std::string out;
  for (const auto& [k, v] : j.items())
    out += (out.empty() ? "" : " ") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  return out;
}

// "Metrics computed: pose, point_to_plane\n\n"; nothing for a store that predates the record.
std::string evaluation_line(const SweepSummary& s) {
  if (s.evaluation.empty()) return "";
  std::string out = "Metrics computed:";
  for (std::size_t i = 0; i < s.evaluation.size(); ++i) out += (i ? ", " : " ") + s.evaluation[i];
  return out + "\n\n";
}

// "85% [70-93%]": a rate with its Wilson interval.
std::string rate_text(const Rate& r) {
  if (r.trials == 0) return "n/a";
  return num(100.0 * r.rate(), 0) + "% [" + num(100.0 * r.low(), 0) + "-" + num(100.0 * r.high(), 0) + "%]";
}

const char* const kOneWayNote =
    "1-way: the paper's point-to-plane error (source points on target planes; m), floor: the truth's own "
    "score on the same points, exc: the excess over it per trial; medians over the trials.";

// The Wilson score interval's centre and half-width at 95%.
constexpr double kZ = 1.959963984540054;

double wilson_bound(const Rate& r, double sign) {
  if (r.trials == 0) return std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(r.trials);
  const double p = r.rate();
  const double z2 = kZ * kZ;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = kZ * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return std::clamp(centre + sign * half, 0.0, 1.0);
}

std::string flags_text(const SweepSummary& s) {
  if (s.flags.empty()) return "";
  std::string out =
      "Converged flag against success (precision: successes among the flagged; recall: flagged "
      "among the successes; 95% Wilson intervals):\n";
  auto line = [](const FlagAgreement& f) {
    return "  " + f.method + ": precision " + rate_text(f.precision) + " (" + std::to_string(f.precision.hits) + "/" +
           std::to_string(f.precision.trials) + "), recall " + rate_text(f.recall) + " (" +
           std::to_string(f.recall.hits) + "/" + std::to_string(f.recall.trials) + ")\n";
  };
  for (const auto& f : s.flags) out += line(f);
  if (s.flags.size() > 1) out += line(s.flags_pooled);
  return out + "\n";
}

using CellKey = std::tuple<int, std::string, std::string>;  // cell, sensor, method

// Per cell, sensor and method, from the trials' reports (the results table keeps the symmetric
// error only): the one-way error, its truth floor and excess, the symmetric floor and excess.
std::map<CellKey, std::array<std::vector<double>, 5>> point_to_plane_floors(const ResultsStore& store) {
  static const char* const fields[5] = {
      "point_to_plane_source_to_target_m", "point_to_plane_source_to_target_truth_m",
      "point_to_plane_source_to_target_excess_m", "point_to_plane_truth_m", "point_to_plane_excess_m"};
  std::map<CellKey, std::array<std::vector<double>, 5>> out;
  for (const auto& [cell, report] : store.reports()) {
    if (!report.contains("results") || !report["results"].is_array()) continue;
    for (const auto& r : report["results"]) {
      if (!r.contains(fields[0])) continue;  // the trial did not compute the point-to-plane error
      auto& acc = out[{cell, r.value("sensor", ""), r.value("method", "")}];
      for (int k = 0; k < 5; ++k) {
        const bool number = r.contains(fields[k]) && r[fields[k]].is_number();
        acc[k].push_back(number ? r[fields[k]].get<double>() : std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  return out;
}

}  // namespace

double Rate::rate() const {
  return trials ? static_cast<double>(hits) / static_cast<double>(trials) : std::numeric_limits<double>::quiet_NaN();
}
double Rate::low() const { return wilson_bound(*this, -1.0); }
double Rate::high() const { return wilson_bound(*this, 1.0); }

double quantile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

SweepSummary summarize_sweep(const std::string& dir, const SuccessCriterion& success) {
  const fs::path db = fs::path(dir) / "results.sqlite";
  if (!fs::is_regular_file(db))
    throw core::ConfigError(db.string(), 0, "", "no results store here (run granary sweep --out " + dir + ")");
  ResultsStore store(db.string(), StoreAccess::kReadOnly);
  SweepSummary s;
  s.name = store.meta("name");
  s.trials_total = store.trials_total();
  s.swept_fields = store.swept_fields();
  if (!store.meta("evaluation").empty()) s.evaluation = nlohmann::json::parse(store.meta("evaluation"));
  const auto trials = store.trials();
  s.trials_finished = trials.size();
  for (const auto& t : trials) s.trials_failed += t.status != "ok";
  if (trials.empty()) {
    throw core::ConfigError(db.string(), 0, "",
                            "holds no finished trial yet (0 of " + std::to_string(s.trials_total) + ")");
  }
  std::map<int, std::string> params;
  for (const auto& t : trials) params[t.cell] = t.params;
  struct Acc {
    std::vector<double> rot, trans, p2pl, time;
    std::size_t ok = 0;
  };
  std::map<std::tuple<int, std::string, std::string>, Acc> acc;
  std::map<std::string, FlagAgreement> flags;
  for (const auto& r : store.results()) {
    Acc& a = acc[{r.cell, r.sensor, r.method}];
    a.rot.push_back(r.rotation_error_deg);
    a.trans.push_back(r.translation_error_m);
    a.p2pl.push_back(r.point_to_plane_error_m);
    a.time.push_back(r.time_ms);
    // NaN compares false: an error that could not be computed is no success.
    const bool ok =
        r.rotation_error_deg <= success.max_rotation_deg && r.translation_error_m <= success.max_translation_m;
    a.ok += ok;
    FlagAgreement& f = flags[r.method];
    f.method = r.method;
    f.precision.trials += r.converged;
    f.precision.hits += r.converged && ok;
    f.recall.trials += ok;
    f.recall.hits += r.converged && ok;
  }
  s.flags_pooled.method = "all methods";
  for (const auto& [method, f] : flags) {
    s.flags.push_back(f);
    s.flags_pooled.precision.hits += f.precision.hits;
    s.flags_pooled.precision.trials += f.precision.trials;
    s.flags_pooled.recall.hits += f.recall.hits;
    s.flags_pooled.recall.trials += f.recall.trials;
  }
  const auto floors = point_to_plane_floors(store);
  for (const auto& [key, a] : acc) {
    CellSummary c;
    c.cell = std::get<0>(key);
    c.params = params[c.cell];
    c.sensor = std::get<1>(key);
    c.method = std::get<2>(key);
    c.trials = a.rot.size();
    c.rotation_median_deg = quantile(a.rot, 0.5);
    c.rotation_p90_deg = quantile(a.rot, 0.9);
    c.rotation_max_deg = quantile(a.rot, 1.0);
    c.translation_median_m = quantile(a.trans, 0.5);
    c.translation_p90_m = quantile(a.trans, 0.9);
    c.translation_max_m = quantile(a.trans, 1.0);
    c.point_to_plane_median_m = quantile(a.p2pl, 0.5);
    const auto f = floors.find(key);
    if (f != floors.end()) {
      c.one_way_median_m = quantile(f->second[0], 0.5);
      c.one_way_truth_median_m = quantile(f->second[1], 0.5);
      c.one_way_excess_median_m = quantile(f->second[2], 0.5);
      c.point_to_plane_truth_median_m = quantile(f->second[3], 0.5);
      c.point_to_plane_excess_median_m = quantile(f->second[4], 0.5);
    }
    c.success_rate = c.trials ? double(a.ok) / double(c.trials) : 0.0;
    c.success = {a.ok, c.trials};
    c.time_median_ms = quantile(a.time, 0.5);
    s.rows.push_back(c);
  }
  return s;
}

std::string summary_table(const SweepSummary& s) {
  std::ostringstream out;
  out << "granary: sweep '" << s.name << "': " << s.trials_finished << " of " << s.trials_total << " trials finished";
  if (s.partial()) out << " (partial: resume with granary sweep SPEC --out DIR --resume)";
  if (s.trials_failed) out << ", " << s.trials_failed << " ended with an error";
  out << "\n\n" << evaluation_line(s);
  char line[512];
  std::snprintf(line, sizeof line, "%-4s %-32s %-7s %-12s %5s %9s %9s %9s %9s %9s %9s %9s %9s %-16s %9s\n", "cell",
                "params", "sensor", "method", "n", "rot med", "rot p90", "rot max", "trans med", "trans p90",
                "1-way med", "floor med", "exc med", "success [95%]", "time ms");
  out << line;
  for (const auto& c : s.rows) {
    std::snprintf(line, sizeof line, "%-4d %-32s %-7s %-12s %5zu %9s %9s %9s %9s %9s %9s %9s %9s %-16s %9s\n",
                  c.cell, params_text(c.params).substr(0, 32).c_str(), c.sensor.c_str(), c.method.c_str(), c.trials,
                  num(c.rotation_median_deg, 3).c_str(), num(c.rotation_p90_deg, 3).c_str(),
                  num(c.rotation_max_deg, 3).c_str(), num(c.translation_median_m, 4).c_str(),
                  num(c.translation_p90_m, 4).c_str(), num(c.one_way_median_m, 4).c_str(),
                  num(c.one_way_truth_median_m, 4).c_str(), num(c.one_way_excess_median_m, 4).c_str(),
                  rate_text(c.success).c_str(), num(c.time_median_ms, 1).c_str());
    out << line;
  }
  out << "\n" << kOneWayNote << "\n\n" << flags_text(s);
  return out.str();
}

std::string summary_csv(const SweepSummary& s) {
  std::ostringstream out;
  out << "cell";
  for (const auto& f : s.swept_fields) out << "," << f;
  out << ",sensor,method,trials,rotation_median_deg,rotation_p90_deg,rotation_max_deg,translation_median_m,"
         "translation_p90_m,translation_max_m,point_to_plane_median_m,one_way_median_m,one_way_truth_median_m,"
         "one_way_excess_median_m,point_to_plane_truth_median_m,point_to_plane_excess_median_m,success_rate,"
         "success_low,success_high,time_median_ms\n";
  for (const auto& c : s.rows) {
    const auto p = nlohmann::json::parse(c.params, nullptr, false);
    out << c.cell;
    for (const auto& f : s.swept_fields) {
      out << ",";
      if (!p.is_discarded() && p.contains(f))
        out << (p[f].is_string() ? "\"" + p[f].get<std::string>() + "\"" : p[f].dump());
    }
    out << "," << c.sensor << "," << c.method << "," << c.trials << "," << num(c.rotation_median_deg, 6) << ","
        << num(c.rotation_p90_deg, 6) << "," << num(c.rotation_max_deg, 6) << "," << num(c.translation_median_m, 6)
        << "," << num(c.translation_p90_m, 6) << "," << num(c.translation_max_m, 6) << ","
        << num(c.point_to_plane_median_m, 6) << "," << num(c.one_way_median_m, 6) << ","
        << num(c.one_way_truth_median_m, 6) << "," << num(c.one_way_excess_median_m, 6) << ","
        << num(c.point_to_plane_truth_median_m, 6) << "," << num(c.point_to_plane_excess_median_m, 6) << ","
        << num(c.success_rate, 4) << "," << num(c.success.low(), 4) << ","
        << num(c.success.high(), 4) << "," << num(c.time_median_ms, 3) << "\n";
  }
  return out.str();
}

std::string summary_markdown(const SweepSummary& s, const std::vector<std::string>& images) {
  std::ostringstream out;
  out << "# Sweep " << s.name << "\n\n" << s.trials_finished << " of " << s.trials_total << " trials finished";
  if (s.partial()) out << " (partial)";
  out << ". Success: rotation error at most 0.5 deg and translation error at most 5 cm against truth (95% Wilson "
         "intervals in brackets).\n\n"
      << evaluation_line(s);
  for (const auto& img : images) out << "![" << img << "](" << img << ")\n\n";
  out << "| cell | params | sensor | method | n | rot median (deg) | rot p90 | trans median (m) | trans p90 | 1-way "
         "median (m) | 1-way floor | 1-way excess | success | time (ms) |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : s.rows) {
    out << "| " << c.cell << " | " << params_text(c.params) << " | " << c.sensor << " | " << c.method << " | "
        << c.trials << " | " << num(c.rotation_median_deg, 3) << " | " << num(c.rotation_p90_deg, 3) << " | "
        << num(c.translation_median_m, 4) << " | " << num(c.translation_p90_m, 4) << " | "
        << num(c.one_way_median_m, 4) << " | " << num(c.one_way_truth_median_m, 4) << " | "
        << num(c.one_way_excess_median_m, 4) << " | " << rate_text(c.success) << " | " << num(c.time_median_ms, 1)
        << " |\n";
  }
  out << "\n" << kOneWayNote << "\n\n" << flags_text(s);
  return out.str();
}

namespace {

// One PNG of one field and sensor, under its final name only once gnuplot has written it whole.
void plot_series(const SweepSummary& s, const std::string& field, const std::string& sensor,
                 std::map<std::string, std::vector<std::array<double, 3>>>& methods, const fs::path& dir,
                 const std::string& base) {
  std::ostringstream dat;
  std::vector<std::string> names;
  for (auto& [method, points] : methods) {
    std::sort(points.begin(), points.end());
    dat << "# " << method << "\n";
    for (const auto& pt : points) dat << pt[0] << " " << pt[1] << " " << pt[2] << "\n";
    dat << "\n\n";
    names.push_back(method);
  }
  const fs::path data = dir / ("." + base + ".dat");
  const fs::path script = dir / ("." + base + ".gp");
  core::write_file_atomically(data.string(), dat.str());
  const std::string final_png = (dir / (base + ".png")).string();
  const auto plot = [&](const std::string& png) {
    std::ostringstream gp;
    gp << "set terminal pngcairo size 900,420 noenhanced\nset output '" << png << "'\n"
       << "set multiplot layout 1,2 title '" << s.name << ": " << sensor << "'\nset grid\nset key top left\n"
       << "set xlabel '" << field << "'\nset ylabel 'median rotation error (deg)'\nset logscale y\nplot ";
    for (std::size_t i = 0; i < names.size(); ++i)
      gp << (i ? ", " : "") << "'" << data.string() << "' index " << i << " using 1:2 with linespoints title '"
         << names[i] << "'";
    gp << "\nunset logscale y\nset ylabel 'success rate'\nset yrange [0:1.05]\nplot ";
    for (std::size_t i = 0; i < names.size(); ++i)
      gp << (i ? ", " : "") << "'" << data.string() << "' index " << i << " using 1:3 with linespoints title '"
         << names[i] << "'";
    gp << "\nunset multiplot\n";
    core::write_file_atomically(script.string(), gp.str());
    if (std::system(("gnuplot '" + script.string() + "' > /dev/null 2>&1").c_str()) != 0 || !core::is_whole_png(png))
      throw std::runtime_error(final_png + ": gnuplot could not write it (is the disk full?)");
  };
  try {
    core::write_file_atomically(final_png, plot);
  } catch (...) {
    fs::remove(data);
    fs::remove(script);
    throw;  // a plot the summary promises and cannot draw is a failed summary, not a shorter one
  }
  fs::remove(data);
  fs::remove(script);
}

}  // namespace

std::vector<std::string> plot_summary(const SweepSummary& s, const std::string& dir) {
  std::vector<std::string> written;
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return written;
  for (const auto& field : s.swept_fields) {
    // sensor -> method -> [(x, median rot, success)]
    std::map<std::string, std::map<std::string, std::vector<std::array<double, 3>>>> series;
    for (const auto& c : s.rows) {
      const auto p = nlohmann::json::parse(c.params, nullptr, false);
      if (p.is_discarded() || !p.contains(field) || !p[field].is_number()) continue;
      series[c.sensor][c.method].push_back({p[field].get<double>(), c.rotation_median_deg, c.success_rate});
    }
    for (auto& [sensor, methods] : series) {
      std::string safe = field;
      std::replace(safe.begin(), safe.end(), '.', '_');
      const std::string base = "plot_" + safe + "_" + sensor;
      try {
        plot_series(s, field, sensor, methods, dir, base);
      } catch (...) {
        for (const auto& w : written) fs::remove(fs::path(dir) / w);  // all the plots, or none
        throw;
      }
      written.push_back(base + ".png");
    }
  }
  return written;
}

}  // namespace granary::studies
