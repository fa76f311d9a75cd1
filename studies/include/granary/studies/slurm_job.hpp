// A study as a Slurm job array: each array task runs one shard of the sweep into its own store
// (resuming it when requeued), and a merge job waits for the array, then merges and summarises.
#pragma once

#include <string>
#include <vector>

namespace granary::studies {

struct SlurmSettings {
  int tasks = 4;                         // array tasks, one shard each
  int jobs = 1;                          // trials at once in a task (its --cpus-per-task)
  std::string partition;                 // "" for the cluster's default
  std::string time = "01:00:00";         // per task, in sbatch's --time format
  std::string memory = "2G";             // per task, sbatch's --mem
  std::vector<std::string> extra_flags;  // further sbatch flags, one #SBATCH line each
};

// Everything a script names, as absolute paths: the granary binary, the spec, the study's
// directory (shards in OUT/shards/I, the merged store and summary in OUT itself).
struct SlurmPaths {
  std::string granary;
  std::string spec;
  std::string out;
};

struct SlurmScripts {
  std::string array;   // OUT/slurm/array.sbatch
  std::string merge;   // OUT/slurm/merge.sbatch
  std::string submit;  // OUT/slurm/submit.sh: sbatch the array, then the merge after it
};

// Throws ConfigError naming the option when a setting cannot go into an #SBATCH line.
SlurmScripts slurm_scripts(const std::string& study_name, const SlurmPaths& paths, const SlurmSettings& settings);

// Writes the three scripts (and OUT/slurm/logs, which sbatch needs before a task starts);
// returns the path of submit.sh.
std::string write_slurm_scripts(const SlurmScripts& scripts, const std::string& out_dir);

}  // namespace granary::studies
