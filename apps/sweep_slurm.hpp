// `granary sweep SPEC --out DIR --slurm [--submit]`: the study as a Slurm job array
// (docs/studies.md), its options beside the sweep's own.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "granary/studies/slurm_job.hpp"

namespace granary::apps {

struct SlurmArgs {
  bool slurm = false;
  bool submit = false;
  studies::SlurmSettings settings;
};

// Adds --slurm, --submit, --tasks, --partition, --time, --mem and --sbatch-flag to `cmd`.
void add_slurm_options(CLI::App& cmd, SlurmArgs& a);

// Writes DIR/slurm/{array.sbatch,merge.sbatch,submit.sh}, and runs submit.sh with --submit.
int run_slurm_sweep(const std::string& spec_path, const std::string& out, int jobs, const SlurmArgs& a);

}  // namespace granary::apps
