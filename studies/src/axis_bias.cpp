#include "granary/studies/axis_bias.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "granary/core/number_text.hpp"

namespace granary::studies {
namespace {

// Two-sided 95% quantile of Student's t with `dof` degrees of freedom.
double t975(std::size_t dof) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof == 0) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return table[dof - 1];
  const double d = static_cast<double>(dof);  // Cornish-Fisher's first terms beyond the table
  return 1.95996 + (1.95996 * 1.95996 * 1.95996 + 1.95996) / (4.0 * d);
}

std::string num(double v, int precision) { return core::fixed_text(v, precision); }

using Key = std::tuple<int, std::string, std::string, std::string, std::string>;  // cell, sensor, target, method, of

// The six signed axes of a report's pose error object ({..._xyz_m, ..._rpy_deg}); false when absent.
bool six_axes(const nlohmann::json& j, const char* xyz, const char* rpy, std::array<double, 6>& v) {
  if (!j.contains(xyz) || !j.contains(rpy) || !j[xyz].is_array() || !j[rpy].is_array()) return false;
  for (int a = 0; a < 3; ++a) {
    const auto& t = j[xyz][a];
    const auto& r = j[rpy][a];
    v[a] = t.is_number() ? t.get<double>() : std::numeric_limits<double>::quiet_NaN();
    v[3 + a] = r.is_number() ? r.get<double>() : std::numeric_limits<double>::quiet_NaN();
  }
  return true;
}

}  // namespace

const std::array<const char*, 6>& axis_names() {
  static const std::array<const char*, 6> names = {"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
  return names;
}

AxisStats axis_stats(const std::vector<double>& values) {
  AxisStats s;
  double sum = 0.0, sum_sq = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.n;
    sum += v;
    sum_sq += v * v;
  }
  if (s.n == 0) return {0, NAN, NAN, NAN, NAN};
  const double n = static_cast<double>(s.n);
  s.mean = sum / n;
  s.rms = std::sqrt(sum_sq / n);
  double dev = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) dev += (v - s.mean) * (v - s.mean);
  }
  s.std = s.n > 1 ? std::sqrt(dev / (n - 1.0)) : std::numeric_limits<double>::quiet_NaN();
  s.ci95 = s.n > 1 ? t975(s.n - 1) * s.std / std::sqrt(n) : std::numeric_limits<double>::quiet_NaN();
  return s;
}

std::vector<AxisBiasRow> axis_bias(const ResultsStore& store) {
  std::map<int, std::string> params;
  for (const auto& t : store.trials()) params[t.cell] = t.params;
  std::map<Key, std::array<std::vector<double>, 6>> samples;
  std::map<std::tuple<int, std::string, std::string>, std::array<std::vector<double>, 6>> bounds;
  for (const auto& [cell, report] : store.reports()) {
    if (report.contains("accuracy_bound")) {
      for (const auto& b : report["accuracy_bound"]) {
        std::array<double, 6> v{};
        if (b.value("valid", false) && six_axes(b, "translation_std_m", "rotation_std_deg", v)) {
          auto& acc = bounds[{cell, b.value("sensor", ""), b.value("target", "")}];
          for (int a = 0; a < 6; ++a) acc[a].push_back(v[a]);
        }
      }
    }
    if (!report.contains("results")) continue;
    for (const auto& r : report["results"]) {
      const auto key = [&, cell = cell](const char* of) {  // a copy: C++17 cannot capture a binding
        return Key{cell, r.value("sensor", ""), r.value("target", ""), r.value("method", ""), of};
      };
      std::array<double, 6> v{};
      if (six_axes(r, "translation_error_xyz_m", "rotation_error_rpy_deg", v)) {
        for (int a = 0; a < 6; ++a) samples[key("estimate")][a].push_back(v[a]);
      }
      if (r.contains("fixed_point") && six_axes(r["fixed_point"], "drift_xyz_m", "drift_rpy_deg", v)) {
        for (int a = 0; a < 6; ++a) samples[key("fixed_point")][a].push_back(v[a]);
      }
    }
  }
  std::vector<AxisBiasRow> rows;
  for (const auto& [key, axes] : samples) {
    AxisBiasRow row;
    std::tie(row.cell, row.sensor, row.target, row.method, row.of) = key;
    row.params = params[row.cell];
    for (int a = 0; a < 6; ++a) row.axes[a] = axis_stats(axes[a]);
    const auto b = bounds.find({row.cell, row.sensor, row.target});
    for (int a = 0; a < 6; ++a) row.bound[a] = b == bounds.end() ? NAN : axis_stats(b->second[a]).mean;
    rows.push_back(row);
  }
  return rows;
}

std::string axis_bias_csv(const std::vector<AxisBiasRow>& rows) {
  std::ostringstream out;
  out << "cell,params,sensor,target,method,of,n";
  for (const char* a : axis_names())
    out << "," << a << "_mean," << a << "_ci95," << a << "_std," << a << "_rms," << a << "_bound";
  out << "\n";
  for (const auto& r : rows) {
    std::string params = r.params;
    for (std::size_t i = 0; (i = params.find('"', i)) != std::string::npos; i += 2) params.insert(i, "\"");
    out << r.cell << ",\"" << params << "\"," << r.sensor << "," << r.target << "," << r.method << "," << r.of << ","
        << r.axes[0].n;
    for (int a = 0; a < 6; ++a) {
      const AxisStats& s = r.axes[a];
      out << "," << num(s.mean, 7) << "," << num(s.ci95, 7) << "," << num(s.std, 7) << "," << num(s.rms, 7) << ","
          << num(r.bound[a], 7);
    }
    out << "\n";
  }
  return out.str();
}

std::string axis_bias_markdown(const std::string& name, const std::vector<AxisBiasRow>& rows) {
  std::ostringstream out;
  out << "# Sweep " << name << ": bias and spread per axis\n\n"
      << "Signed error E = T_gt^-1 * T_est of T_target_source in the source's frame, per axis: mean +- the 95% "
         "interval of the mean / standard deviation / RMS; x, y, z in mm, roll, pitch, yaw in deg. `estimate`: "
         "from the run's initial extrinsics; `fixed_point`: the method started at the truth.\n\n"
      << "| cell | pair | method | of | n | x (mm) | y (mm) | z (mm) | roll (deg) | pitch (deg) | yaw (deg) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out << "| " << r.cell << " | " << r.sensor << " -> " << r.target << " | " << r.method << " | " << r.of << " | "
        << r.axes[0].n;
    for (int a = 0; a < 6; ++a) {
      const double scale = a < 3 ? 1000.0 : 1.0;
      const int precision = a < 3 ? 1 : 3;
      const AxisStats& s = r.axes[a];
      out << " | " << num(scale * s.mean, precision) << " +- " << num(scale * s.ci95, precision) << " / "
          << num(scale * s.std, precision) << " / " << num(scale * s.rms, precision);
    }
    out << " |\n";
  }
  out << "\nThe same over the pair's accuracy bound (docs/metrics.md#accuracy-bound), per axis: bias |mean| / "
         "bound and spread std / bound (RMS / bound = sqrt(bias^2 + spread^2)).\n\n"
      << "| cell | pair | method | of | x | y | z | roll | pitch | yaw |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    if (!std::isfinite(r.bound[0])) continue;
    out << "| " << r.cell << " | " << r.sensor << " -> " << r.target << " | " << r.method << " | " << r.of;
    for (int a = 0; a < 6; ++a) {
      out << " | " << num(std::abs(r.axes[a].mean) / r.bound[a], 1) << " / " << num(r.axes[a].std / r.bound[a], 1);
    }
    out << " |\n";
  }
  return out.str();
}

}  // namespace granary::studies
