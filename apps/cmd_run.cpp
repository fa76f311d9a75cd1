// granary run: simulate -> register -> evaluate one experiment, print the paper's table.
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/progress.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/experiment/report.hpp"
#include "granary/registration/pipeline.hpp"
#include "seed_option.hpp"
#include "thread_option.hpp"

namespace granary::apps {
namespace {

struct RunOptions {
  std::string experiment;
  std::string out = "granary-out";
  std::optional<std::uint64_t> seed;
  int threads = 0;
  bool quiet = false;
};

int run(const RunOptions& options) {
  const auto thread_limit = limit_threads(options.threads);
  experiment::ExperimentConfig config =
      options.experiment.empty()
          ? experiment::parse_experiment(experiment::default_experiment_yaml(), "<built-in default>")
          : experiment::load_experiment(options.experiment);
  if (options.seed) config.seed = *options.seed;
  core::require_writable_directory(options.out, "--out");
  // On stdout: stderr holds warnings and the one line of an error.
  double beams = 0.0;
  for (const auto& mount : config.rig.sensors) beams += mount.model.beams_per_frame();
  // How large the run is, before it starts (docs/limits.md): the beams decide the simulation's time.
  std::cout << "granary: running '" << config.name << "' (" << config.source << "), seed " << config.seed << ": "
            << config.rig.sensors.size() << " sensors, " << static_cast<long long>(beams) << " beams per frame\n"
            << std::flush;
  core::TerminalProgress terminal(!options.quiet);
  experiment::ExperimentOutcome outcome;
  try {
    outcome = experiment::run_experiment(config, {}, terminal.callback());
  } catch (const registration::PipelineError& e) {  // the rig or the pipeline fields of this file
    throw core::ConfigError(config.source, 0, "", e.what());
  }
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
  cmd->add_flag("--quiet", options->quiet, "no progress line on a terminal's stderr");
  add_seed_option(cmd, options->seed);
  add_threads_option(cmd, options->threads);
  return {cmd, [options] { return run(*options); }};
}

}  // namespace granary::apps
