#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "granary/core/config_error.hpp"
#include "granary/core/config_reader.hpp"
#include "granary/core/random.hpp"
#include "granary/core/yaml_text.hpp"
#include "granary/studies/sweep.hpp"
#include "photo_trials.hpp"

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

// A swept field must name a place in the experiment: no empty name, no empty segment.
void check_field_path(core::MapReader& r, const std::string& where, const std::string& field) {
  const bool empty_segment = field.empty() || field.front() == '.' || field.back() == '.' ||
                             field.find("..") != std::string::npos;
  if (empty_segment) {
    r.fail(where, "expected a dotted experiment field such as pipeline.voxel_leaf_m, got '" + field + "'");
  }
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
  if (parts.empty()) spec.fail(field, "expected a dotted experiment field");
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

int line_of(const YAML::Exception& e) { return e.mark.line >= 0 ? e.mark.line + 1 : 0; }

YAML::Node load_spec_root(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = core::parse_yaml(yaml_text, source);
  if (!root || !root.IsMap()) {
    throw core::ConfigError(source, 0, "", "expected a map with name, experiment, seeds and grid or random");
  }
  return root;
}

// `experiment`: the built-in default experiment, or a file relative to the spec's directory.
std::string read_experiment_text(core::MapReader& r, const std::string& base_dir) {
  const std::string experiment = r.text("experiment", "default");
  if (experiment == "default") return experiment::default_experiment_yaml();
  const std::filesystem::path path = std::filesystem::path(base_dir) / experiment;
  if (!std::ifstream(path)) r.fail("experiment", "expected 'default' or a readable experiment file, got '" + experiment + "'");
  return core::read_text_file(path.string(), "experiment file");
}

bool names_pipeline_field(const YAML::Node& overrides, const char* field) {
  return overrides.IsMap() && overrides["pipeline"] && overrides["pipeline"].IsMap() && overrides["pipeline"][field];
}

// The experiment every trial starts from: `overrides` applied to the experiment's text. Studies
// of the built-in default run the native GICP alone unless the overrides name the methods:
// thousands of trials of all six methods cost the paper's PCL methods' time for little.
std::string with_overrides(core::MapReader& r, const std::string& experiment_text, bool built_in_default) {
  const std::string kind = r.has("photo") ? "photo" : "experiment";
  YAML::Node base = core::parse_yaml(experiment_text, r.text(kind, "default"));
  if (base.IsNull()) base = YAML::Node(YAML::NodeType::Map);  // an empty file: every default
  if (!base.IsMap()) r.fail(kind, "expected a file holding a map of " + kind + " fields");
  const YAML::Node overrides = r.has("overrides") ? r.node("overrides") : YAML::Node();
  if (built_in_default && !names_pipeline_field(overrides, "methods")) {
    base["pipeline"]["methods"] = YAML::Load("[gicp_native]");
    base["pipeline"]["primary_method"] = "gicp_native";
  }
  // A methods list without its primary method takes the first listed, as in an experiment
  // file: the base's primary_method need not be among the new methods.
  if (names_pipeline_field(overrides, "methods") && !names_pipeline_field(overrides, "primary_method") &&
      base["pipeline"].IsMap()) {
    base["pipeline"].remove("primary_method");
  }
  if (r.has("overrides")) {
    if (!overrides.IsMap()) r.fail("overrides", "expected a map of experiment fields");
    merge_into(base, overrides);
  }
  YAML::Emitter e;
  e << base;
  return e.c_str();
}

// `seeds`: a count n (seeds 1..n) or a list of distinct seeds; seed 1 alone when absent.
std::vector<std::uint64_t> read_seeds(core::MapReader& r) {
  if (!r.has("seeds")) return {1};
  const YAML::Node s = r.node("seeds");
  std::vector<std::uint64_t> seeds;
  if (s.IsScalar()) {
    const int n = r.integer("seeds", 1, 1, static_cast<int>(kMaxTrials));
    for (int i = 1; i <= n; ++i) seeds.push_back(static_cast<std::uint64_t>(i));
    return seeds;
  }
  if (!s.IsSequence() || s.size() == 0) r.fail("seeds", "expected a count or a list of non-negative integers");
  if (s.size() > kMaxTrials)
    r.fail("seeds", "expected at most " + std::to_string(kMaxTrials) + " seeds (docs/limits.md)");
  for (const auto& v : s) {
    std::uint64_t seed = 0;
    try {
      seed = v.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      r.fail("seeds", "expected a count or a list of non-negative integers");
    }
    // Two trials with one key would be one stored row: the sweep could never be complete.
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) {
      r.fail("seeds", "expected distinct seeds, got " + std::to_string(seed) + " twice");
    }
    seeds.push_back(seed);
  }
  return seeds;
}

// `grid`: every combination of the listed values, the first field varying slowest.
void read_grid(core::MapReader& r, SweepSpec& spec) {
  const YAML::Node g = r.node("grid");
  if (!g.IsMap() || g.size() == 0) r.fail("grid", "expected a map of field -> list of values");
  double cells = 1.0;
  for (const auto& kv : g) cells *= kv.second.IsSequence() ? static_cast<double>(kv.second.size()) : 1.0;
  if (cells > static_cast<double>(kMaxTrials)) {
    r.fail("grid", "expected at most " + std::to_string(kMaxTrials) + " cells (docs/limits.md), got " +
                       std::to_string(static_cast<long long>(cells)));
  }
  spec.cells = {SweepCell{}};
  for (const auto& kv : g) {
    const std::string field = kv.first.Scalar();
    check_field_path(r, "grid", field);
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      r.fail("grid." + field, "expected a non-empty list of values");
    if (std::find(spec.swept_fields.begin(), spec.swept_fields.end(), field) != spec.swept_fields.end())
      r.fail("grid." + field, "expected each field once");
    // Two equal values would be two cells with one configuration: trial keys would not be unique.
    std::set<std::string> values;
    for (const auto& v : kv.second) {
      if (!values.insert(emitted(v)).second)
        r.fail("grid." + field, "expected distinct values, got " + emitted(v) + " twice");
    }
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
}

// `random`: `samples` cells, each field drawn uniformly in [min, max] from its own stream of the
// sampling `seed`, so that the same seed gives the same cells.
void read_random(core::MapReader& r, SweepSpec& spec) {
  core::MapReader rr = core::child_map(r, "random");
  const int samples = rr.integer("samples", 10, 1, static_cast<int>(kMaxTrials));
  const auto seed = static_cast<std::uint64_t>(rr.integer("seed", 1, 0));
  if (!rr.has("fields")) rr.fail("fields", "expected a map of field -> {min, max}");
  core::MapReader fields = core::child_map(rr, "fields");
  std::vector<std::tuple<std::string, double, double>> ranges;
  for (const auto& kv : rr.node("fields")) {
    const std::string field = kv.first.Scalar();
    check_field_path(rr, "fields", field);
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
    for (const auto& [field, lo, hi] : ranges) {
      const double u = core::uniform01(core::derive_seed(seed, core::stream_id(field)), static_cast<std::uint64_t>(i));
      c.values.emplace_back(field, YAML::Node(lo + (hi - lo) * u));
    }
    spec.cells.push_back(c);
  }
}

// `evaluation: [pose, point_to_plane, ...]`: the metrics the spec's outputs need.
experiment::EvaluationSet read_evaluation(core::MapReader& r) {
  if (!r.has("evaluation")) return {};
  const YAML::Node list = r.node("evaluation");
  std::string expected = "expected a list of metrics out of";
  for (const auto& n : experiment::evaluation_names()) expected += " " + n;
  if (!list.IsSequence()) r.fail("evaluation", expected);
  std::vector<std::string> names;
  for (const auto& n : list) {
    if (!n.IsScalar()) r.fail("evaluation", expected);
    names.push_back(n.as<std::string>());
  }
  std::string problem;
  const auto set = experiment::evaluation_set_of(names, problem);
  if (!set) r.fail("evaluation", expected + "; " + problem);
  return *set;
}

// The cells: a grid, a random sample, or the base experiment alone.
void read_cells(core::MapReader& r, SweepSpec& spec) {
  const bool grid = r.has("grid");
  const bool random = r.has("random");
  if (grid && random) r.fail("random", "expected either grid or random, not both");
  if (grid) {
    read_grid(r, spec);
  } else if (random) {
    read_random(r, spec);
  } else {
    spec.cells = {SweepCell{}};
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
    if (photo) {
      for (std::uint64_t seed : seeds) {
        SweepTrial t;
        t.key = "c" + std::to_string(c) + "-s" + std::to_string(seed);
        t.cell = static_cast<int>(c);
        t.seed = seed;
        t.photo = photo_trial(YAML::Clone(doc), seed, cell_source, photo_base_dir);
        out.push_back(std::move(t));
      }
      continue;
    }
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

namespace {

// A YAML document in one spelling: maps with sorted keys, flow style, no comments, so that two
// files meaning the same experiment give the same text.
std::string canonical(const YAML::Node& n) {
  if (n.IsMap()) {
    std::map<std::string, std::string> sorted;
    for (const auto& kv : n) sorted[kv.first.Scalar()] = canonical(kv.second);
    std::string out = "{";
    for (const auto& [k, v] : sorted) out += (out.size() > 1 ? "," : "") + k + ":" + v;
    return out + "}";
  }
  if (n.IsSequence()) {
    std::string out = "[";
    for (const auto& v : n) out += (out.size() > 1 ? "," : "") + canonical(v);
    return out + "]";
  }
  return n.IsScalar() ? n.Scalar() : "~";
}

}  // namespace

std::string SweepSpec::fingerprint() const {
  // The granary that runs the trials is part of what they are: another version may compute other numbers.
  std::string text = std::string("granary ") + GRANARY_VERSION + "\n" + (photo ? "photo " : "") +
                     canonical(YAML::Load(base_yaml));
  for (const auto& c : cells) text += "\n" + c.label();
  for (auto s : seeds) text += " " + std::to_string(s);
  if (!evaluation.full()) {  // a partial evaluation stores other rows: not resumable into a full one
    for (const auto& m : evaluation.names()) text += " " + m;
  }
  return std::to_string(core::stream_id(text));
}

SweepSpec parse_sweep_spec(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = load_spec_root(yaml_text, source);
  SweepSpec spec;
  spec.source = source;
  try {
    core::MapReader r(source, root, "");
    spec.name = r.text("name", std::filesystem::path(source).stem().string());
    spec.photo = r.has("photo");
    if (spec.photo && r.has("experiment")) r.fail("photo", "expected experiment or photo, not both");
    if (spec.photo && r.has("evaluation")) r.fail("evaluation", "is a LiDAR study's: a photo trial scores everything");
    const std::string experiment_text =
        spec.photo ? read_photo_text(r, base_dir, &spec.photo_base_dir) : read_experiment_text(r, base_dir);
    spec.base_yaml = with_overrides(r, experiment_text, !spec.photo && r.text("experiment", "default") == "default");
    spec.seeds = read_seeds(r);
    read_cells(r, spec);
    const std::size_t trials = spec.cells.size() * spec.seeds.size();
    if (trials > kMaxTrials) {
      r.fail("seeds", "expected at most " + std::to_string(kMaxTrials) +
                          " trials (cells x seeds, docs/limits.md), got " + std::to_string(spec.cells.size()) + " x " +
                          std::to_string(spec.seeds.size()));
    }
    spec.evaluation = read_evaluation(r);
    r.reject_unknown();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(source, line_of(e), "", "unexpected YAML structure: " + e.msg);
  }
  spec.trials();  // validates every cell's experiment now, before anything runs
  return spec;
}

SweepSpec load_sweep_spec(const std::string& path) {
  return parse_sweep_spec(core::read_text_file(path, "sweep spec"), path,
                          std::filesystem::path(path).parent_path().string());
}

}  // namespace granary::studies
