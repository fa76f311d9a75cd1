#include "granary/sim/lidar_catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/yaml_text.hpp"
#include "granary/scenes/semantic_class.hpp"

namespace granary::sim {
namespace {

void read_physics(core::MapReader& f, LidarPhysics& p) {
  p.min_range_m = f.non_negative("min_range_m", p.min_range_m);
  p.max_range_m = f.positive("max_range_m", p.max_range_m);
  p.max_range_reflectivity =
      f.number("max_range_reflectivity", p.max_range_reflectivity, 1e-6, 1.0, "a reflectivity in (0, 1]");
  p.range_cap_m = f.positive("range_cap_m", std::max(p.range_cap_m, p.max_range_m));
  p.range_noise_sigma_m = f.non_negative("range_noise_sigma_m", p.range_noise_sigma_m);
  p.range_noise_per_m = f.non_negative("range_noise_per_m", p.range_noise_per_m);
  p.angular_jitter_sigma_rad =
      core::deg_to_rad(f.non_negative("angular_jitter_sigma_deg", core::rad_to_deg(p.angular_jitter_sigma_rad)));
  p.dropout = f.boolean("dropout", p.dropout);
  if (f.has("reflectivity")) {
    const YAML::Node n = f.node("reflectivity");
    core::MapReader r(f.file(), n, f.field("reflectivity"));
    if (!n.IsMap()) r.fail_at(n, f.field("reflectivity"), "expected a map of semantic class: reflectivity");
    for (const auto& kv : n) {
      const auto c = scenes::semantic_class_from_string(kv.first.Scalar());
      if (!c) r.fail_at(kv.first, r.field(kv.first.Scalar()), "expected a semantic class name (docs/scenes.md)");
      p.reflectivity[static_cast<int>(*c)] = r.number(kv.first.Scalar(), 0.0, 0.0, 1.0, "a reflectivity in [0, 1]");
    }
  }
  p.beam_divergence_rad =
      core::deg_to_rad(f.non_negative("beam_divergence_deg", core::rad_to_deg(p.beam_divergence_rad)));
  p.divergence_subrays = f.integer("divergence_subrays", p.divergence_subrays, 2, 16);
  const std::string rule = f.text("return_rule", to_string(p.return_rule));
  if (rule == "first")
    p.return_rule = ReturnRule::kFirst;
  else if (rule == "strongest")
    p.return_rule = ReturnRule::kStrongest;
  else if (rule == "mean")
    p.return_rule = ReturnRule::kMean;
  else
    f.fail("return_rule", "expected one of first, strongest, mean, got '" + rule + "'");
  p.echo_separation_m = f.positive("echo_separation_m", p.echo_separation_m);
  p.dust_rate_per_m = f.non_negative("dust_rate_per_m", p.dust_rate_per_m);
  p.dust_intensity = f.non_negative("dust_intensity", p.dust_intensity);
  p.max_returns = f.integer("max_returns", p.max_returns, 1, 3);
}

// Runs validate(), turning "NAME.FIELD: expected ..." into a ConfigError at `f`.
void validated_model(const core::MapReader& f, const LidarModel& m) {
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(": expected ");
    const std::string key =
        colon == std::string::npos ? "" : what.substr(what.find('.') + 1, colon - what.find('.') - 1);
    f.fail(key, colon == std::string::npos ? what : what.substr(colon + 2));
  }
}

TablePattern read_pattern_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::ConfigError(path, 0, "", "expected a readable pattern CSV (time_s, azimuth_deg, zenith_deg)");
  TablePattern t;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double time = 0, azimuth_deg = 0, zenith_deg = 0;
    if (!(fields >> time)) {
      if (number == 1 || line.find_first_not_of(" \t\r") == std::string::npos) continue;  // header, blank
      throw core::ConfigError(path, number, "time_s", "expected a number in the first column");
    }
    if (!(fields >> azimuth_deg >> zenith_deg) || !std::isfinite(time) || time < 0) {
      throw core::ConfigError(path, number, "", "expected time_s >= 0, azimuth_deg, zenith_deg[, ring]");
    }
    double ring = 0;
    if (!(fields >> ring)) ring = 0;
    if (ring < 0 || ring > 65535) throw core::ConfigError(path, number, "ring", "expected an integer in [0, 65535]");
    const double a = core::deg_to_rad(azimuth_deg);
    const double z = core::deg_to_rad(zenith_deg);
    t.time_s.push_back(static_cast<float>(time));
    t.directions.emplace_back(static_cast<float>(std::sin(z) * std::cos(a)),
                              static_cast<float>(std::sin(z) * std::sin(a)), static_cast<float>(std::cos(z)));
    t.rings.push_back(static_cast<std::uint16_t>(ring));
  }
  if (t.directions.empty()) throw core::ConfigError(path, 0, "", "expected at least one beam line");
  return t;
}

LidarModel read_model(core::MapReader& f, const std::string& name, const std::string& base_dir) {
  LidarModel m;
  m.name = name;
  const std::string density = f.text("density", "sparse");
  if (density != "sparse" && density != "dense") f.fail("density", "expected sparse or dense, got '" + density + "'");
  m.density = density == "dense" ? Density::kDense : Density::kSparse;
  const std::string pattern = f.text("pattern", "");
  if (pattern == "spinning") {
    m.pattern = ScanPattern::kSpinning;
    if (f.has("elevations_deg")) {
      for (double e : f.numbers("elevations_deg", 0)) m.spinning.elevations_rad.push_back(core::deg_to_rad(e));
    } else {
      core::MapReader u(f.file(), f.node("elevations_from"), f.field("elevations_from"));
      const double lo = u.number("min_deg", 0, -89.9, 89.9, "an angle in (-90, 90)");
      const double hi = u.number("max_deg", 0, -89.9, 89.9, "an angle in (-90, 90)");
      const int count = u.integer("count", 0, 2, 65535);
      if (!(hi > lo) || count == 0) u.fail("max_deg", "expected min_deg < max_deg and a count of at least 2");
      u.reject_unknown();
      for (int i = 0; i < count; ++i)
        m.spinning.elevations_rad.push_back(core::deg_to_rad(lo + (hi - lo) * i / (count - 1)));
    }
    m.spinning.columns = f.integer("columns", m.spinning.columns, 1, 1 << 20);
    m.spinning.period_s = f.positive("period_s", m.spinning.period_s, 10.0);
  } else if (pattern == "risley") {
    m.pattern = ScanPattern::kRisley;
    const YAML::Node prisms = f.node("prisms");
    if (!prisms.IsSequence() || prisms.size() != 2) f.fail("prisms", "expected a list of two prisms");
    for (int i = 0; i < 2; ++i) {
      core::MapReader p(f.file(), prisms[i], f.field("prisms") + "[" + std::to_string(i) + "]");
      RisleyPrism& prism = i == 0 ? m.risley.prism1 : m.risley.prism2;
      prism.deviation_rad = core::deg_to_rad(p.non_negative("deviation_deg", 0.0));
      prism.wedge_angle_rad = core::deg_to_rad(p.non_negative("wedge_angle_deg", 0.0));
      prism.refractive_index = p.number("refractive_index", 1.5, 1.0, 4.0, "an index in [1, 4]");
      prism.rate_hz = p.number("rate_hz", 0.0, -1e5, 1e5, "a rate in Hz");
      prism.phase_rad = core::deg_to_rad(p.number("phase_deg", 0.0, -360, 360, "an angle in [-360, 360]"));
      if (prism.deviation_rad == 0.0 && prism.wedge_angle_rad == 0.0) {
        p.fail("deviation_deg", "expected deviation_deg, or wedge_angle_deg with refractive_index");
      }
      p.reject_unknown();
    }
    const std::string boresight = f.text("boresight", "x");
    if (boresight != "x" && boresight != "z")
      f.fail("boresight", "expected x (forward) or z (up), got '" + boresight + "'");
    m.risley.boresight = boresight == "z" ? RisleyPattern::Boresight::kZ : RisleyPattern::Boresight::kX;
    if (f.has("emitter_offsets_deg")) {
      const YAML::Node list = f.node("emitter_offsets_deg");
      if (!list.IsSequence() || list.size() == 0) f.fail("emitter_offsets_deg", "expected a non-empty list of [h, v]");
      m.risley.emitter_offsets_rad.clear();
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].IsSequence() || list[i].size() != 2) {
          f.fail_at(list[i], f.field("emitter_offsets_deg") + "[" + std::to_string(i) + "]", "expected [h_deg, v_deg]");
        }
        double h = 0.0, v = 0.0;
        if (!YAML::convert<double>::decode(list[i][0], h) || !YAML::convert<double>::decode(list[i][1], v) ||
            !std::isfinite(h) || !std::isfinite(v)) {
          f.fail_at(list[i], f.field("emitter_offsets_deg") + "[" + std::to_string(i) + "]", "expected [h_deg, v_deg]");
        }
        m.risley.emitter_offsets_rad.emplace_back(core::deg_to_rad(h), core::deg_to_rad(v));
      }
    }
    m.risley.point_rate_hz = f.positive("point_rate_hz", m.risley.point_rate_hz);
    m.risley.integration_time_s = f.positive("integration_time_s", m.risley.integration_time_s, 10.0);
  } else if (pattern == "table") {
    m.pattern = ScanPattern::kTable;
    std::filesystem::path csv = f.text("pattern_csv", "");
    if (csv.empty()) f.fail("pattern_csv", "expected the path of the pattern CSV");
    if (csv.is_relative()) csv = std::filesystem::path(base_dir) / csv;
    m.table = read_pattern_csv(csv.string());
    m.table.integration_time_s = f.non_negative("integration_time_s", 0.0);
  } else {
    f.fail("pattern", "expected spinning, risley or table, got '" + pattern + "'");
  }
  core::MapReader physics(f.file(), f.node("physics"), f.field("physics"));
  read_physics(physics, m.physics);
  physics.reject_unknown();
  return m;
}

const YAML::Node& catalogue() {
  static const YAML::Node root = core::parse_yaml(lidar_catalogue_yaml(), "sim/catalogue/lidars.yaml");
  return root;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<std::string> lidar_model_names() {
  std::vector<std::string> names;
  for (const auto& kv : catalogue()) names.push_back(kv.first.Scalar());
  return names;
}

std::optional<LidarModel> lidar_model_by_name(const std::string& name) {
  const YAML::Node& root = catalogue();
  if (name.empty() || !root[name]) return std::nullopt;
  try {
    core::MapReader f("sim/catalogue/lidars.yaml", root[name], name);
    LidarModel m = read_model(f, name, ".");
    f.reject_unknown();
    validated_model(f, m);
    return m;
  } catch (const YAML::Exception& e) {
    throw core::ConfigError("sim/catalogue/lidars.yaml", e.mark.line + 1, name, "expected a valid entry: " + e.msg);
  }
}

LidarModel load_lidar_model(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  if (ends_with(path, ".csv")) {
    LidarModel m;
    m.name = stem;
    m.pattern = ScanPattern::kTable;
    m.density = Density::kDense;
    m.table = read_pattern_csv(path);
    m.validate();
    return m;
  }
  if (!std::ifstream(path)) throw core::ConfigError(path, 0, "", "expected a readable LiDAR model file");
  const YAML::Node root = core::parse_yaml(core::read_text_file(path, "LiDAR model file"), path);
  try {
    core::MapReader f(path, root, "");
    const std::string name = f.text("name", stem);
    LidarModel m = read_model(f, name, std::filesystem::path(path).parent_path().string());
    f.reject_unknown();
    validated_model(f, m);
    return m;
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(path, e.mark.line + 1, "", "expected a LiDAR model map: " + e.msg);
  }
}

LidarModel resolve_lidar_model(const std::string& name_or_path, const std::string& base_dir, const std::string& file,
                               int line, const std::string& field) {
  if (auto m = lidar_model_by_name(name_or_path)) return *m;
  if (ends_with(name_or_path, ".yaml") || ends_with(name_or_path, ".yml") || ends_with(name_or_path, ".csv")) {
    std::filesystem::path p = name_or_path;
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    return load_lidar_model(p.string());
  }
  std::string names;
  for (const auto& n : lidar_model_names()) names += (names.empty() ? "" : ", ") + n;
  throw core::ConfigError(
      file, line, field,
      "expected one of " + names + ", or a model .yaml / pattern .csv path, got '" + name_or_path + "'");
}

void apply_lidar_overrides(LidarModel& model, const YAML::Node& overrides, const std::string& file,
                           const std::string& field) {
  core::MapReader f(file, overrides, field);
  try {
    if (f.has("integration_time_s")) {
      const double t = f.positive("integration_time_s", 0.1, 10.0);
      if (model.pattern == ScanPattern::kRisley)
        model.risley.integration_time_s = t;
      else if (model.pattern == ScanPattern::kTable)
        model.table.integration_time_s = t;
      else
        f.fail("integration_time_s", "expected a Risley or pattern-table model (spinning ones have period_s)");
    }
    if (f.has("columns")) {
      if (model.pattern != ScanPattern::kSpinning) f.fail("columns", "expected a spinning model");
      model.spinning.columns = f.integer("columns", model.spinning.columns, 1, 1 << 20);
    }
    read_physics(f, model.physics);
    f.reject_unknown();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(file, e.mark.line + 1, field, "expected a map of model overrides: " + e.msg);
  }
  validated_model(f, model);
}

}  // namespace granary::sim
