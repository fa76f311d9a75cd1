// granary run: simulate -> register -> evaluate one experiment, print the paper's table.
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"
#include "thread_option.hpp"

namespace granary::apps {
namespace {

struct RunOptions {
  std::string experiment;
  std::string out = "granary-out";
  std::optional<std::uint64_t> seed;
  int threads = 0;
};

int run(const RunOptions& options) {
  const auto thread_limit = limit_threads(options.threads);
  experiment::ExperimentConfig config =
      options.experiment.empty()
          ? experiment::parse_experiment(experiment::default_experiment_yaml(), "<built-in default>")
          : experiment::load_experiment(options.experiment);
  if (options.seed) config.seed = *options.seed;
  core::require_writable_directory(options.out, "--out");
  std::cerr << "granary: running '" << config.name << "' (" << config.source << "), seed " << config.seed << "\n";
  const experiment::ExperimentOutcome outcome = experiment::run_experiment(config);
  for (const auto& w : outcome.scene_warnings) std::cerr << "granary: warning: " << w << "\n";
  experiment::write_outputs(outcome, options.out);
  std::cout << experiment::paper_table(outcome);
  for (const auto& w : outcome.warnings) std::cout << "warning: " << w << "\n";
  std::cout << "\nwrote " << options.out << "/report.json, " << options.out << "/report.md, " << options.out
            << "/top_view_{before,after}.png, " << options.out << "/extrinsics_{gt,init,est}.yaml, " << options.out
            << "/clouds/*.pcd\n";
  return kExitOk;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "simulate -> register -> evaluate one experiment");
  cmd->add_option("experiment", options->experiment,
                  "experiment YAML (default: the built-in experiments/default.yaml)");
  cmd->add_option("--out", options->out, "output directory")->capture_default_str();
  cmd->add_option("--seed", options->seed, "override the experiment's seed");
  add_threads_option(cmd, options->threads);
  return {cmd, [options] { return run(*options); }};
}

}  // namespace granary::apps
