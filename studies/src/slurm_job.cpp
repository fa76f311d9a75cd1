#include "granary/studies/slurm_job.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "granary/core/config_error.hpp"

namespace granary::studies {
namespace {

namespace fs = std::filesystem;

// Single-quoted for bash, so that any path survives word splitting and expansion.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// An #SBATCH line ends at its first space and at the line's end: refuse values that hold either.
void check_token(const std::string& option, const std::string& value, bool may_be_empty) {
  if (value.empty() && may_be_empty) return;
  if (value.empty() || value.find_first_of(" \t\r\n") != std::string::npos) {
    throw core::ConfigError(option, 0, "", "expected one word without spaces, got '" + value + "'");
  }
}

// The #SBATCH lines both jobs share.
std::string common_lines(const SlurmSettings& s) {
  std::ostringstream out;
  if (!s.partition.empty()) out << "#SBATCH --partition=" << s.partition << "\n";
  out << "#SBATCH --time=" << s.time << "\n";
  out << "#SBATCH --mem=" << s.memory << "\n";
  for (const auto& f : s.extra_flags) out << "#SBATCH " << f << "\n";
  return out.str();
}

std::string array_script(const std::string& name, const SlurmPaths& p, const SlurmSettings& s) {
  const fs::path out(p.out);
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# granary study '" << name << "': shard $SLURM_ARRAY_TASK_ID of " << s.tasks << " per array task.\n"
    << "#SBATCH --job-name=granary-" << name << "\n"
    << "#SBATCH --array=1-" << s.tasks << "\n"
    << "#SBATCH --cpus-per-task=" << s.jobs << "\n"
    << common_lines(s)
    // A preempted or failed task may be requeued; its log keeps both attempts.
    << "#SBATCH --requeue\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << (out / "slurm" / "logs" / "array_%A_%a.out").string() << "\n"
    << "set -euo pipefail\n"
    // --resume on every attempt: a requeued task runs only the trials its store lacks.
    << "exec " << quoted(p.granary) << " sweep " << quoted(p.spec) << " --out "
    << quoted((out / "shards").string() + "/") << "\"$SLURM_ARRAY_TASK_ID\" --shard \"$SLURM_ARRAY_TASK_ID/" << s.tasks
    << "\" --jobs " << s.jobs << " --resume --quiet\n";
  return o.str();
}

std::string merge_script(const std::string& name, const SlurmPaths& p, const SlurmSettings& s) {
  const fs::path out(p.out);
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# granary study '" << name << "': merges the " << s.tasks
    << " shard stores once every array task has succeeded.\n"
    << "#SBATCH --job-name=granary-" << name << "-merge\n"
    << "#SBATCH --cpus-per-task=1\n"
    << common_lines(s) << "#SBATCH --output=" << (out / "slurm" / "logs" / "merge_%j.out").string() << "\n"
    << "set -euo pipefail\n"
    << quoted(p.granary) << " merge";
  for (int i = 1; i <= s.tasks; ++i) o << " " << quoted((out / "shards" / std::to_string(i)).string());
  o << " --out " << quoted(p.out) << "\n" << quoted(p.granary) << " summarize " << quoted(p.out) << "\n";
  return o.str();
}

std::string submit_script(const std::string& out_dir) {
  const std::string dir = quoted((fs::path(out_dir) / "slurm").string());
  return "#!/bin/bash\n"
         "# Submits the array, then the merge with --dependency=afterok on it.\n"
         "set -euo pipefail\n"
         "array=$(sbatch --parsable " +
         dir +
         "/array.sbatch)\n"
         "array=${array%%;*}\n"
         "merge=$(sbatch --parsable --dependency=afterok:\"$array\" " +
         dir +
         "/merge.sbatch)\n"
         "echo \"granary: submitted array job ${array} and merge job ${merge%%;*}\"\n";
}

}  // namespace

SlurmScripts slurm_scripts(const std::string& study_name, const SlurmPaths& paths, const SlurmSettings& settings) {
  if (settings.tasks < 1) throw core::ConfigError("--tasks", 0, "", "expected at least 1");
  if (settings.jobs < 1) throw core::ConfigError("--jobs", 0, "", "expected at least 1");
  check_token("--partition", settings.partition, true);
  check_token("--time", settings.time, false);
  check_token("--mem", settings.memory, false);
  for (const auto& f : settings.extra_flags) {
    check_token("--sbatch-flag", f, false);
    if (f.rfind("-", 0) != 0) throw core::ConfigError("--sbatch-flag", 0, "", "expected an option, got '" + f + "'");
  }
  check_token("the sweep spec's name", study_name, false);
  check_token("--out", paths.out, false);  // it goes into the #SBATCH --output lines
  return {array_script(study_name, paths, settings), merge_script(study_name, paths, settings),
          submit_script(paths.out)};
}

std::string write_slurm_scripts(const SlurmScripts& scripts, const std::string& out_dir) {
  const fs::path dir = fs::path(out_dir) / "slurm";
  fs::create_directories(dir / "logs");
  const auto write = [&dir](const char* file, const std::string& text) {
    std::ofstream out(dir / file);
    out << text;
    if (!out) throw core::ConfigError((dir / file).string(), 0, "", "cannot be written");
    fs::permissions(dir / file, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  };
  write("array.sbatch", scripts.array);
  write("merge.sbatch", scripts.merge);
  write("submit.sh", scripts.submit);
  return (dir / "submit.sh").string();
}

}  // namespace granary::studies
