#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <filesystem>

#include "granary/core/config_error.hpp"
#include "granary/core/progress.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"
#include "granary/photo/photo_report.hpp"
#include "granary/registration/pipeline.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"
#include "granary/studies/results_store.hpp"
#include "granary/studies/store_lock.hpp"
#include "granary/studies/sweep.hpp"

namespace granary::studies {
namespace {

std::string params_json(const SweepCell& cell) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [field, value] : cell.values) {
    YAML::Emitter e;
    e << YAML::Flow << value;
    // Numbers stay numbers, so that summaries can sort and plot them.
    try {
      j[field] = value.IsScalar() ? nlohmann::json(value.as<double>()) : nlohmann::json(e.c_str());
    } catch (const YAML::Exception&) {
      j[field] = e.c_str();
    }
  }
  return j.dump();
}

// A photo trial's report: the one `granary photo` writes, without its pictures.
nlohmann::json photo_report(const photo::PhotoExperiment& e) {
  const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument(e.scene));
  return nlohmann::json::parse(photo::report_json(photo::make_report(photo::run_photo(e, scene))));
}

// One trial, its report into `report`; a trial that throws (bad geometry for its cell) is a
// stored result with its error, not the end of the sweep.
StoredTrial run_trial(const SweepSpec& spec, const SweepTrial& t, nlohmann::json& report) {
  StoredTrial row;
  row.trial = t.key;
  row.cell = t.cell;
  row.seed = t.seed;
  row.params = params_json(spec.cells[static_cast<std::size_t>(t.cell)]);
  const auto start = std::chrono::steady_clock::now();
  try {
    report = spec.photo ? photo_report(t.photo) : experiment::report_json(experiment::run_experiment(t.config, spec.evaluation));
    row.status = "ok";
  } catch (const std::exception& e) {
    row.status = "error";
    row.error = e.what();
  }
  row.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace

SweepRunSummary run_sweep(const SweepSpec& spec, const std::string& dir, const SweepOptions& options) {
  if (options.jobs < 1) throw core::ConfigError("--jobs", 0, "", "expected at least 1");
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count) {
    throw core::ConfigError("--shard", 0, "", "expected I/N with 1 <= I <= N");
  }
  const std::vector<SweepTrial> all = spec.trials();
  std::vector<const SweepTrial*> mine;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % options.shard_count) == options.shard_index - 1) mine.push_back(&all[i]);
  }

  namespace fs = std::filesystem;
  const fs::path db_path = fs::path(dir) / "results.sqlite";
  fs::create_directories(dir);
  const StoreLock lock(dir);  // before the look for a store: two sweeps cannot both find none
  if (fs::exists(db_path) && !options.resume) {
    throw core::ConfigError(db_path.string(), 0, "",
                            "a results store is already here (pass --resume to complete it, or another --out)");
  }
  ResultsStore store(db_path.string(), StoreAccess::kReadWrite);
  const std::string fingerprint = spec.fingerprint();
  const std::string stored = store.meta("fingerprint");
  if (!stored.empty() && stored != fingerprint) {
    throw core::ConfigError(db_path.string(), 0, "",
                            "was made by another sweep spec (its trials differ from " + spec.source + "'s)");
  }
  store.set_meta("fingerprint", fingerprint);
  store.set_meta("name", spec.name);
  store.set_meta("spec", spec.source);
  store.set_meta("granary_version", GRANARY_VERSION);
  store.set_meta("trials_total", std::to_string(all.size()));
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& c : spec.cells) cells.push_back(c.label());
  store.set_meta("cells", cells.dump());
  nlohmann::json fields = spec.swept_fields;
  store.set_meta("swept_fields", fields.dump());
  store.set_meta("evaluation", nlohmann::json(spec.evaluation.names()).dump());
  if (spec.photo) store.set_meta("kind", "photo");  // what summarize and check read the trials as

  const std::set<std::string> done = store.trial_keys();
  std::vector<const SweepTrial*> pending;
  for (const SweepTrial* t : mine) {
    if (!done.count(t->key)) pending.push_back(t);
  }
  SweepRunSummary summary;
  summary.total = mine.size();
  summary.skipped = mine.size() - pending.size();
  std::atomic<std::size_t> failed{0};
  core::TerminalProgress terminal(!options.quiet);
  core::StageProgress progress(terminal.callback(), "trials", pending.size());

  tbb::task_arena arena(options.jobs);
  arena.execute([&] {
    tbb::parallel_for(
        std::size_t{0}, pending.size(),
        [&](std::size_t i) {
          nlohmann::json report;
          const StoredTrial row = run_trial(spec, *pending[i], report);
          if (row.status != "ok") ++failed;
          store.add_trial(row, report);
          progress.tick();
        },
        tbb::simple_partitioner());
  });
  summary.finished = pending.size();
  summary.failed = failed;
  return summary;
}

}  // namespace granary::studies
