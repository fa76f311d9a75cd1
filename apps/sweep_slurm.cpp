#include "sweep_slurm.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "command.hpp"
#include "granary/core/config_error.hpp"
#include "granary/studies/sweep.hpp"

namespace granary::apps {

namespace fs = std::filesystem;

void add_slurm_options(CLI::App& cmd, SlurmArgs& a) {
  CLI::Option* slurm =
      cmd.add_flag("--slurm", a.slurm, "write a Slurm job array (one shard a task) and its merge job into DIR/slurm");
  if (CLI::Option* shard = cmd.get_option_no_throw("--shard")) slurm->excludes(shard);  // the array shards
  cmd.add_flag("--submit", a.submit, "with --slurm: submit them with sbatch")->needs(slurm);
  cmd.add_option("--tasks", a.settings.tasks, "with --slurm: array tasks (shards)")
      ->capture_default_str()
      ->needs(slurm);
  cmd.add_option("--partition", a.settings.partition, "with --slurm: partition (default: the cluster's)")->needs(slurm);
  cmd.add_option("--time", a.settings.time, "with --slurm: time limit per task")->capture_default_str()->needs(slurm);
  cmd.add_option("--mem", a.settings.memory, "with --slurm: memory per task")->capture_default_str()->needs(slurm);
  cmd.add_option("--sbatch-flag", a.settings.extra_flags, "with --slurm: another sbatch flag (repeatable)")
      ->allow_extra_args(false)
      ->needs(slurm);
}

int run_slurm_sweep(const std::string& spec_path, const std::string& out, int jobs, const SlurmArgs& a) {
  const studies::SweepSpec spec = studies::load_sweep_spec(spec_path);  // a bad spec fails here, not on the cluster
  const std::size_t trials = spec.trials().size();
  if (static_cast<std::size_t>(a.settings.tasks) > trials) {
    throw core::ConfigError("--tasks", 0, "",
                            "expected at most the " + std::to_string(trials) + " trials of " + spec_path + ", got " +
                                std::to_string(a.settings.tasks));
  }
  studies::SlurmSettings settings = a.settings;
  settings.jobs = jobs;
  // Absolute paths: the tasks start in whatever directory the cluster gives them.
  fs::path out_dir = fs::absolute(out).lexically_normal();
  if (!out_dir.has_filename()) out_dir = out_dir.parent_path();  // "study/"
  const studies::SlurmPaths paths{fs::canonical("/proc/self/exe").string(), fs::absolute(spec_path).string(),
                                  out_dir.string()};
  const std::string submit =
      studies::write_slurm_scripts(studies::slurm_scripts(spec.name, paths, settings), paths.out);
  std::cout << "granary: wrote " << paths.out << "/slurm/array.sbatch (" << settings.tasks << " tasks, " << trials
            << " trials), merge.sbatch and submit.sh\n";
  if (!a.submit) return kExitOk;
  const std::string command = "bash '" + submit + "'";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("sbatch failed: " + command);
  return kExitOk;
}

}  // namespace granary::apps
