// One granary subcommand: its CLI11 parser and what runs when it is chosen. Each subcommand lives
// in its own apps/cmd_<name>.cpp and is listed once in main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace granary::apps {

// Exit codes of the command line (docs/cli.md).
constexpr int kExitOk = 0;
constexpr int kExitFailedCheck = 1;
constexpr int kExitInvalidInput = 2;

struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;  // called after parsing when `parser` was chosen; returns the exit code
};

// `granary run [EXPERIMENT.yaml] [--out DIR] [--seed N] [--threads N]`
Command add_run_command(CLI::App& app);
// `granary simulate EXPERIMENT.yaml --out DIR [--seed N]`
Command add_simulate_command(CLI::App& app);

// `granary register --cloud NAME=FILE ... [--init EXTRINSICS.yaml] [--config PIPELINE.yaml] --out DIR
//                   [--threads N]`
Command add_register_command(CLI::App& app);

// `granary sweep SPEC.yaml --out DIR [--jobs N] [--shard I/N] [--resume] [--quiet]`,
// `granary sweep SPEC.yaml --out DIR --slurm [--tasks N] ... [--submit]` (apps/sweep_slurm.hpp),
// `granary merge DIR... --out DIR`, `granary summarize DIR`
Command add_sweep_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_summarize_command(CLI::App& app);

// `granary check REPORT|DIR --baseline BASELINE.json`
Command add_check_command(CLI::App& app);

// `granary evaluate --cloud NAME=FILE.pcd ... --extrinsics EST.yaml [--reference NAME]
//                   [--truth GT.yaml] [--out DIR]`
Command add_evaluate_command(CLI::App& app);

// `granary scene generate|info|render ...` (docs/cli.md)
Command add_scene_command(CLI::App& app);

// `granary photo [EXPERIMENT.yaml] [--out DIR] [--seed N]` (docs/photo.md)
Command add_photo_command(CLI::App& app);

}  // namespace granary::apps
