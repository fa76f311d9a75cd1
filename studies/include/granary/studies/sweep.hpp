// A study: many trials of one experiment, over a grid or a seeded random sample of any of its
// fields, N seeds per cell, run in parallel and committed one by one to an SQLite store.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "granary/experiment/evaluation_set.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/photo/photo_experiment.hpp"

namespace granary::studies {

// One value per swept field, keyed by the field's dotted path ("pipeline.voxel_leaf_m").
struct SweepCell {
  std::vector<std::pair<std::string, YAML::Node>> values;
  std::string label() const;  // "pipeline.voxel_leaf_m=0.1, ..." ("(base)" for none)
};

struct SweepTrial {
  std::string key;  // "c<cell>-s<seed>": stable across runs, shards and resumes
  int cell = 0;
  std::uint64_t seed = 0;
  experiment::ExperimentConfig config;  // a LiDAR study's
  photo::PhotoExperiment photo;         // a photo study's (SweepSpec::photo)
};

// The most trials (cells x seeds), and so cells or seeds, one study may hold (docs/limits.md):
// each trial's experiment is parsed and kept when the spec is read.
constexpr std::size_t kMaxTrials = 100'000;

struct SweepSpec {
  std::string name;
  std::string source;  // the spec file
  std::vector<SweepCell> cells;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> swept_fields;  // in order

  // cells x seeds, cell-major. Every trial's experiment is parsed (and so validated) here.
  std::vector<SweepTrial> trials() const;
  // A fingerprint of what the store holds: granary's version, the experiment canonicalised (key
  // order, comments and spacing do not count), the cells and the seeds. A store made by another
  // spec is refused on --resume, and stores of different sweeps by merge.
  std::string fingerprint() const;

  std::string base_yaml;  // the experiment with the spec's overrides applied
  // `evaluation:`: the metrics each trial computes. Every one by default, so that a spec written
  // before the field keeps its numbers, its summary columns and its fingerprint.
  experiment::EvaluationSet evaluation;

  // `photo:` instead of `experiment:`: the trials are `granary photo` runs of a preset or a photo
  // experiment file, whose relative paths are from photo_base_dir.
  bool photo = false;
  std::string photo_base_dir;
};

// Throws ConfigError naming the spec file and the field. `experiment:` is "default" (the built-in
// experiment) or a path relative to the spec file; `photo:` is close-range, uav or a photo
// experiment file relative to the spec file.
SweepSpec load_sweep_spec(const std::string& path);
SweepSpec parse_sweep_spec(const std::string& yaml_text, const std::string& source_name, const std::string& base_dir);

struct SweepOptions {
  int jobs = 1;
  int shard_index = 1;  // 1-based: this process runs trial i when i % shard_count == shard_index - 1
  int shard_count = 1;
  bool resume = false;
  bool quiet = false;
};

struct SweepRunSummary {
  std::size_t total = 0;     // trials of this shard
  std::size_t skipped = 0;   // already in the store (resume)
  std::size_t finished = 0;  // run now
  std::size_t failed = 0;    // of those, ended with an error (stored with status "error")
};

// Runs the missing trials of this shard into DIR/results.sqlite. Throws ConfigError when the
// store exists without --resume, or was made by another spec.
SweepRunSummary run_sweep(const SweepSpec& spec, const std::string& dir, const SweepOptions& options);

}  // namespace granary::studies
