#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/studies/sweep.hpp"
#include "granary/sim/random.hpp"
#include "granary/core/config_reader.hpp"

namespace granary::studies {
namespace {


std::string emitted(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::vector<std::string> split_path(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream s(dotted);
  for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
  return parts;
}

// The element of `list` that a path segment names.
std::size_t list_index(const YAML::Node& list, const std::string& segment, core::MapReader& spec,
                       const std::string& field) {
  std::size_t index = 0;
  try {
    index = std::stoul(segment);
  } catch (const std::exception&) {
    spec.fail(field, "expected a list index at '" + segment + "'");
  }
  if (index >= list.size()) {
    spec.fail(field, "expected an index below " + std::to_string(list.size()) + " at '" + segment + "'");
  }
  return index;
}

// Sets the node at a dotted path ("pipeline.registration.max_iterations", "sensors.1.xyz_m"),
// creating maps on the way. A number segment indexes a list.
void set_path(YAML::Node root, const std::vector<std::string>& parts, const YAML::Node& value, core::MapReader& spec,
              const std::string& field) {
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (node.IsSequence()) {
      node.reset(node[list_index(node, p, spec, field)]);
    } else {
      if (!node[p]) node[p] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[p]);
    }
    if (node.IsScalar()) spec.fail(field, "expected a map or a list at '" + p + "'");
  }
  if (node.IsSequence()) {
    node[list_index(node, parts.back(), spec, field)] = value;
  } else {
    node[parts.back()] = value;
  }
}

// Overrides: every leaf of `overrides` replaces the experiment's value at the same path.
void merge_into(YAML::Node base, const YAML::Node& overrides) {
  for (const auto& kv : overrides) {
    const std::string key = kv.first.Scalar();
    if (kv.second.IsMap() && base[key] && base[key].IsMap()) {
      YAML::Node child = base[key];
      merge_into(child, kv.second);
    } else {
      base[key] = YAML::Clone(kv.second);
    }
  }
}

}  // namespace

std::string SweepCell::label() const {
  if (values.empty()) return "(base)";
  std::string out;
  for (const auto& [field, value] : values) out += (out.empty() ? "" : ", ") + field + "=" + emitted(value);
  return out;
}

std::vector<SweepTrial> SweepSpec::trials() const {
  std::vector<SweepTrial> out;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    YAML::Node doc = YAML::Load(base_yaml);
    for (const auto& [field, value] : cells[c].values) {
      core::MapReader dummy(source, YAML::Node(YAML::NodeType::Map), "");
      set_path(doc, split_path(field), value, dummy, field);
    }
    YAML::Emitter e;
    e << doc;
    const std::string cell_source = source + " (cell " + std::to_string(c) + ": " + cells[c].label() + ")";
    experiment::ExperimentConfig config;
    try {
      config = experiment::parse_experiment(e.c_str(), cell_source);
    } catch (const core::ConfigError& error) {
      // Without the line: it counts lines of the cell's experiment as emitted here, which no file holds.
      throw core::ConfigError(error.file, 0, error.field, error.message);
    }
    for (std::uint64_t seed : seeds) {
      SweepTrial t;
      t.key = "c" + std::to_string(c) + "-s" + std::to_string(seed);
      t.cell = static_cast<int>(c);
      t.seed = seed;
      t.config = config;
      t.config.seed = seed;
      out.push_back(std::move(t));
    }
  }
  return out;
}

std::string SweepSpec::fingerprint() const {
  std::string text = base_yaml;
  for (const auto& c : cells) text += "\n" + c.label();
  for (auto s : seeds) text += " " + std::to_string(s);
  return std::to_string(core::stream_id(text));
}

SweepSpec parse_sweep_spec(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "invalid YAML: " + e.msg);
  }
  if (!root || !root.IsMap()) throw core::ConfigError(source, 0, "", "expected a map with name, experiment, seeds and grid or random");
  SweepSpec spec;
  spec.source = source;
  try {
    core::MapReader r(source, root, "");
    spec.name = r.text("name", std::filesystem::path(source).stem().string());
    const std::string experiment = r.text("experiment", "default");
    std::string base_text;
    if (experiment == "default") {
      base_text = experiment::default_experiment_yaml();
    } else {
      const std::filesystem::path p = std::filesystem::path(base_dir) / experiment;
      std::ifstream in(p);
      if (!in) r.fail("experiment", "expected 'default' or a readable experiment file, got '" + experiment + "'");
      std::stringstream text;
      text << in.rdbuf();
      base_text = text.str();
    }
    YAML::Node base = YAML::Load(base_text);
    if (r.has("overrides")) {
      const YAML::Node o = r.node("overrides");
      if (!o.IsMap()) r.fail("overrides", "expected a map of experiment fields");
      merge_into(base, o);
    } else {
      r.node("overrides");
    }
    {
      YAML::Emitter e;
      e << base;
      spec.base_yaml = e.c_str();
    }
    if (r.has("seeds")) {
      const YAML::Node s = r.node("seeds");
      if (s.IsScalar()) {
        const int n = r.integer("seeds", 1, 1);
        for (int i = 1; i <= n; ++i) spec.seeds.push_back(static_cast<std::uint64_t>(i));
      } else if (s.IsSequence() && s.size() > 0) {
        for (const auto& v : s) {
          std::uint64_t seed = 0;
          try {
            seed = v.as<std::uint64_t>();
          } catch (const YAML::Exception&) {
            r.fail("seeds", "expected a count or a list of non-negative integers");
          }
          // Two trials with one key would be one stored row: the sweep could never be complete.
          if (std::find(spec.seeds.begin(), spec.seeds.end(), seed) != spec.seeds.end()) {
            r.fail("seeds", "expected distinct seeds, got " + std::to_string(seed) + " twice");
          }
          spec.seeds.push_back(seed);
        }
      } else {
        r.fail("seeds", "expected a count or a list of non-negative integers");
      }
    } else {
      r.node("seeds");
      spec.seeds = {1};
    }
    const bool grid = r.has("grid");
    const bool random = r.has("random");
    if (grid && random) r.fail("random", "expected either grid or random, not both");
    spec.cells = {SweepCell{}};
    if (grid) {
      const YAML::Node g = r.node("grid");
      if (!g.IsMap() || g.size() == 0) r.fail("grid", "expected a map of field -> list of values");
      for (const auto& kv : g) {
        const std::string field = kv.first.Scalar();
        if (!kv.second.IsSequence() || kv.second.size() == 0) r.fail("grid." + field, "expected a non-empty list of values");
        spec.swept_fields.push_back(field);
        std::vector<SweepCell> next;
        for (const auto& cell : spec.cells) {
          for (const auto& v : kv.second) {
            SweepCell c = cell;
            c.values.emplace_back(field, YAML::Clone(v));
            next.push_back(c);
          }
        }
        spec.cells = std::move(next);
      }
    } else if (random) {
      core::MapReader rr = core::child_map(r, "random");
      const int samples = rr.integer("samples", 10, 1);
      const auto seed = static_cast<std::uint64_t>(rr.integer("seed", 1, 0));
      if (!rr.has("fields")) rr.fail("fields", "expected a map of field -> {min, max}");
      core::MapReader fields = core::child_map(rr, "fields");
      std::vector<std::tuple<std::string, double, double>> ranges;
      for (const auto& kv : rr.node("fields")) {
        const std::string field = kv.first.Scalar();
        core::MapReader f = core::child_map(fields, field);
        const double lo = f.number("min", 0.0);
        const double hi = f.number("max", 0.0);
        if (!(hi > lo)) f.fail("max", "expected max > min");
        f.reject_unknown();
        ranges.emplace_back(field, lo, hi);
        spec.swept_fields.push_back(field);
      }
      rr.reject_unknown();
      spec.cells.clear();
      for (int i = 0; i < samples; ++i) {
        SweepCell c;
        for (std::size_t f = 0; f < ranges.size(); ++f) {
          const auto& [field, lo, hi] = ranges[f];
          const double u = core::uniform01(core::derive_seed(seed, core::stream_id(field)), static_cast<std::uint64_t>(i));
          c.values.emplace_back(field, YAML::Node(lo + (hi - lo) * u));
        }
        spec.cells.push_back(c);
      }
    } else {
      r.node("grid");
      r.node("random");
    }
    r.reject_unknown();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
  spec.trials();  // validates every cell's experiment now, before anything runs
  return spec;
}

SweepSpec load_sweep_spec(const std::string& path) {
  return parse_sweep_spec(core::read_text_file(path, "sweep spec"), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace granary::studies
