// granary sweep / merge / summarize: studies of many trials, kept in an SQLite store.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/studies/axis_bias.hpp"
#include "granary/studies/photo_summary.hpp"
#include "granary/studies/rig_summary.hpp"
#include "granary/studies/store_merge.hpp"
#include "granary/studies/sweep.hpp"
#include "granary/studies/sweep_summary.hpp"
#include "sweep_slurm.hpp"
#include "thread_option.hpp"

namespace granary::apps {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string spec;
  std::string out;
  int jobs = 1;
  std::string shard = "1/1";
  bool resume = false;
  bool quiet = false;
  SlurmArgs slurm;
};

int run_sweep(const SweepArgs& a) {
  if (a.jobs < 1 || a.jobs > kMaxThreads) {
    throw core::ConfigError("--jobs", 0, "", "expected a count from 1 to " + std::to_string(kMaxThreads));
  }
  if (a.slurm.slurm) return run_slurm_sweep(a.spec, a.out, a.jobs, a.slurm);
  studies::SweepOptions options;
  options.jobs = a.jobs;
  options.resume = a.resume;
  options.quiet = a.quiet;
  const auto slash = a.shard.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    options.shard_index = std::stoi(a.shard.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    options.shard_count = std::stoi(a.shard.substr(slash + 1), &used);
    if (used != a.shard.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw core::ConfigError("--shard", 0, "", "expected I/N, got '" + a.shard + "'");
  }
  const studies::SweepSpec spec = studies::load_sweep_spec(a.spec);
  core::require_writable_directory(a.out, "--out");
  const studies::SweepRunSummary s = studies::run_sweep(spec, a.out, options);
  std::cout << "granary: sweep '" << spec.name << "' shard " << a.shard << ": " << s.finished << " trials run, "
            << s.skipped << " already stored, " << s.failed << " ended with an error; " << a.out << "/results.sqlite\n";
  return kExitOk;
}

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int run_merge(const MergeArgs& a) {
  const studies::MergeSummary m = studies::merge_stores(a.dirs, a.out);
  std::cout << "granary: merged " << a.dirs.size() << " stores into " << a.out << "/results.sqlite: " << m.added
            << " trials added, " << m.total << " in all\n";
  return kExitOk;
}

struct SummarizeArgs {
  std::string dir;
  double max_rotation_deg = studies::SuccessCriterion{}.max_rotation_deg;
  double max_translation_m = studies::SuccessCriterion{}.max_translation_m;
};

// A photo study's summary: its own columns, no success thresholds (docs/studies.md).
int summarize_photo(const studies::SweepSummary& s, const studies::ResultsStore& store, const std::string& dir) {
  const std::vector<studies::PhotoCellSummary> rows = studies::photo_summary(store);
  std::cout << studies::photo_summary_table(s.name, rows);
  core::OutputFiles files(dir);
  core::write_file_atomically(files.path("summary.csv"), studies::photo_summary_csv(rows));
  core::write_file_atomically(files.path("summary.md"), studies::photo_summary_markdown(s.name, rows));
  files.commit();
  const fs::path d(dir);
  std::cout << "\nwrote " << (d / "summary.csv").string() << ", " << (d / "summary.md").string() << "\n";
  return kExitOk;
}

int run_summarize(const SummarizeArgs& a) {
  studies::SuccessCriterion success{a.max_rotation_deg, a.max_translation_m};
  const studies::SweepSummary s = studies::summarize_sweep(a.dir, success);
  {
    const studies::ResultsStore store((fs::path(a.dir) / "results.sqlite").string(), studies::StoreAccess::kReadOnly);
    if (studies::is_photo_store(store)) {
      core::require_writable_directory(a.dir, "summarize DIR");
      return summarize_photo(s, store, a.dir);
    }
  }
  core::require_writable_directory(a.dir, "summarize DIR");
  std::cout << studies::summary_table(s);
  core::OutputFiles files(a.dir);
  core::write_file_atomically(files.path("summary.csv"), studies::summary_csv(s));
  const std::vector<std::string> images = studies::plot_summary(s, a.dir);
  for (const auto& i : images) files.path(i);
  core::write_file_atomically(files.path("summary.md"), studies::summary_markdown(s, images));
  const studies::ResultsStore store((fs::path(a.dir) / "results.sqlite").string(), studies::StoreAccess::kReadOnly);
  const std::vector<studies::AxisBiasRow> bias = studies::axis_bias(store);
  core::write_file_atomically(files.path("bias.csv"), studies::axis_bias_csv(bias));
  core::write_file_atomically(files.path("bias.md"), studies::axis_bias_markdown(s.name, bias));
  const std::vector<studies::RigCellSummary> rig = studies::rig_summary(store, success);
  core::write_file_atomically(files.path("rig.csv"), studies::rig_summary_csv(rig));
  core::write_file_atomically(files.path("rig.md"), studies::rig_summary_markdown(s.name, rig));
  files.commit();
  const fs::path d(a.dir);
  std::cout << "\nwrote " << (d / "summary.csv").string() << ", " << (d / "summary.md").string() << ", "
            << (d / "bias.csv").string() << ", " << (d / "bias.md").string() << ", " << (d / "rig.csv").string()
            << ", " << (d / "rig.md").string();
  for (const auto& i : images) std::cout << ", " << (d / i).string();
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "run a study: many trials over a grid or random sample, into SQLite");
  cmd->add_option("spec", a->spec, "sweep spec YAML")->required();
  cmd->add_option("--out", a->out, "output directory (holds results.sqlite)")->required();
  cmd->add_option("--jobs", a->jobs, "trials run at once")->capture_default_str();
  cmd->add_option("--shard", a->shard, "run slice I of N (1-based), for a scheduler's job array")
      ->capture_default_str();
  cmd->add_flag("--resume", a->resume, "complete an interrupted sweep: run only the missing trials");
  cmd->add_flag("--quiet", a->quiet, "no progress bar");
  add_slurm_options(*cmd, a->slurm);
  return {cmd, [a] { return run_sweep(*a); }};
}

Command add_merge_command(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("merge", "union the results stores of sweep shards");
  cmd->add_option("dirs", a->dirs, "sweep output directories")->required();
  cmd->add_option("--out", a->out, "output directory")->required();
  return {cmd, [a] { return run_merge(*a); }};
}

Command add_summarize_command(CLI::App& app) {
  auto a = std::make_shared<SummarizeArgs>();
  CLI::App* cmd =
      app.add_subcommand("summarize", "per cell median / p90 / max errors, success rate; CSV, Markdown, plots");
  cmd->add_option("dir", a->dir, "sweep output directory")->required();
  cmd->add_option("--success-rotation-deg", a->max_rotation_deg, "success: rotation error at most")
      ->capture_default_str();
  cmd->add_option("--success-translation-m", a->max_translation_m, "success: translation error at most")
      ->capture_default_str();
  return {cmd, [a] { return run_summarize(*a); }};
}

}  // namespace granary::apps
