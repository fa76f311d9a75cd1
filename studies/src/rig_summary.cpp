#include "granary/studies/rig_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "granary/core/number_text.hpp"

namespace granary::studies {
namespace {

std::string num(double v, int precision) { return core::fixed_text(v, precision); }

double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string rate_text(const Rate& r) {
  if (r.trials == 0) return "n/a";
  return num(100.0 * r.rate(), 0) + "% [" + num(100.0 * r.low(), 0) + "-" + num(100.0 * r.high(), 0) + "%]";
}

struct Samples {
  std::vector<double> rot, trans;
  std::size_t ok = 0;
  int pairs_min = std::numeric_limits<int>::max();
  int pairs_max = 0;
};

// One trial's whole rig in one frame: its worst sensor, and whether every sensor succeeded.
struct Worst {
  double rot = 0.0, trans = 0.0;
  bool all_ok = true;
  int pairs_min = std::numeric_limits<int>::max(), pairs_max = 0;
};

using Key = std::tuple<int, std::string, std::string, std::string>;  // cell, frame, method, sensor

void add(Samples& s, double rot, double trans, bool ok, int pairs_min, int pairs_max) {
  s.rot.push_back(rot);
  s.trans.push_back(trans);
  s.ok += ok;
  s.pairs_min = std::min(s.pairs_min, pairs_min);
  s.pairs_max = std::max(s.pairs_max, pairs_max);
}

}  // namespace

std::vector<RigCellSummary> rig_summary(const ResultsStore& store, const SuccessCriterion& success) {
  std::map<int, std::string> params;
  for (const auto& t : store.trials()) params[t.cell] = t.params;
  std::map<Key, Samples> samples;
  for (const auto& [cell, report] : store.reports()) {
    if (!report.contains("rig_errors") || !report["rig_errors"].is_array()) continue;
    std::map<std::pair<std::string, std::string>, Worst> worst;  // (frame, method)
    for (const auto& e : report["rig_errors"]) {
      const std::string frame = e.value("frame", "");
      const std::string method = e.value("method", "");
      const double rot = number(e, "rotation_error_deg");
      const double trans = number(e, "translation_error_m");
      const int pairs = e.value("pairs", 0);
      // NaN compares false: an error that could not be computed is no success.
      const bool ok = rot <= success.max_rotation_deg && trans <= success.max_translation_m;
      add(samples[{cell, frame, method, e.value("sensor", "")}], rot, trans, ok, pairs, pairs);
      Worst& w = worst[{frame, method}];
      w.rot = std::isfinite(rot) ? std::max(w.rot, rot) : std::numeric_limits<double>::infinity();
      w.trans = std::isfinite(trans) ? std::max(w.trans, trans) : std::numeric_limits<double>::infinity();
      w.all_ok = w.all_ok && ok;
      w.pairs_min = std::min(w.pairs_min, pairs);
      w.pairs_max = std::max(w.pairs_max, pairs);
    }
    for (const auto& [fm, w] : worst)
      add(samples[{cell, fm.first, fm.second, kWholeRig}], w.rot, w.trans, w.all_ok, w.pairs_min, w.pairs_max);
  }
  std::vector<RigCellSummary> rows;
  for (const auto& [key, s] : samples) {
    RigCellSummary r;
    std::tie(r.cell, r.frame, r.method, r.sensor) = key;
    r.params = params[r.cell];
    r.pairs_min = s.pairs_min;
    r.pairs_max = s.pairs_max;
    r.trials = s.rot.size();
    r.rotation_median_deg = quantile(s.rot, 0.5);
    r.rotation_p90_deg = quantile(s.rot, 0.9);
    r.translation_median_m = quantile(s.trans, 0.5);
    r.translation_p90_m = quantile(s.trans, 0.9);
    r.success = {s.ok, r.trials};
    rows.push_back(r);
  }
  // The whole rig first within each (cell, frame, method).
  const auto order = [](const RigCellSummary& r) {
    return std::make_tuple(r.cell, r.frame, r.method, r.sensor != kWholeRig, r.sensor);
  };
  std::sort(rows.begin(), rows.end(), [&](const auto& a, const auto& b) { return order(a) < order(b); });
  return rows;
}

std::string rig_summary_csv(const std::vector<RigCellSummary>& rows) {
  std::ostringstream out;
  out << "cell,params,frame,sensor,method,pairs_min,pairs_max,trials,rotation_median_deg,rotation_p90_deg,"
         "translation_median_m,translation_p90_m,success_rate,success_low,success_high\n";
  for (const auto& r : rows) {
    std::string params = r.params;
    for (std::size_t i = 0; (i = params.find('"', i)) != std::string::npos; i += 2) params.insert(i, "\"");
    out << r.cell << ",\"" << params << "\"," << r.frame << "," << r.sensor << "," << r.method << "," << r.pairs_min
        << "," << r.pairs_max << "," << r.trials << "," << num(r.rotation_median_deg, 6) << ","
        << num(r.rotation_p90_deg, 6) << "," << num(r.translation_median_m, 6) << "," << num(r.translation_p90_m, 6)
        << "," << num(r.success.rate(), 4) << "," << num(r.success.low(), 4) << "," << num(r.success.high(), 4)
        << "\n";
  }
  return out.str();
}

std::string rig_summary_markdown(const std::string& name, const std::vector<RigCellSummary>& rows) {
  std::ostringstream out;
  out << "# Sweep " << name << ": the rig in one common frame\n\n"
      << "Error against truth of each sensor's estimated pose in the frame of another (T_frame_sensor; the "
         "reference's initial extrinsic cancels). `pairs`: registrations composed between the two along the "
         "tree. `all`: per trial the worst sensor in that frame, a success when every sensor succeeds.\n\n"
      << "| cell | params | frame | sensor | method | pairs | n | rot median (deg) | rot p90 | trans median (m) | "
         "trans p90 | success |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const std::string pairs = r.pairs_min == r.pairs_max ? std::to_string(r.pairs_min)
                                                         : std::to_string(r.pairs_min) + "-" + std::to_string(r.pairs_max);
    out << "| " << r.cell << " | " << r.params << " | " << r.frame << " | " << r.sensor << " | " << r.method << " | "
        << pairs << " | " << r.trials << " | " << num(r.rotation_median_deg, 3) << " | " << num(r.rotation_p90_deg, 3)
        << " | " << num(r.translation_median_m, 4) << " | " << num(r.translation_p90_m, 4) << " | "
        << rate_text(r.success) << " |\n";
  }
  return out.str();
}

}  // namespace granary::studies
