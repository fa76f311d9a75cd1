// The Slurm job array of a study: what the generated scripts ask of sbatch, and what the array
// task's command line is once bash has read it (a stand-in granary records its arguments).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../config_error_of.hpp"
#include "granary/studies/slurm_job.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

bool has_line(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l == line) return true;
  }
  return false;
}

SlurmSettings three_tasks() {
  SlurmSettings s;
  s.tasks = 3;
  s.jobs = 2;
  s.partition = "debug";
  s.time = "00:10:00";
  s.memory = "1G";
  s.extra_flags = {"--account=grain", "--qos=short"};
  return s;
}

const SlurmPaths kPaths{"/opt/granary/bin/granary", "/home/a/my specs/it's.yaml", "/scratch/smoke"};

TEST(SlurmJobTest, TheArrayRunsOneResumedShardPerTaskIntoItsOwnStore) {
  const SlurmScripts s = slurm_scripts("smoke", kPaths, three_tasks());
  for (const char* line :
       {"#!/bin/bash", "#SBATCH --job-name=granary-smoke", "#SBATCH --array=1-3", "#SBATCH --cpus-per-task=2",
        "#SBATCH --partition=debug", "#SBATCH --time=00:10:00", "#SBATCH --mem=1G", "#SBATCH --account=grain",
        "#SBATCH --qos=short", "#SBATCH --requeue", "#SBATCH --open-mode=append",
        "#SBATCH --output=/scratch/smoke/slurm/logs/array_%A_%a.out"}) {
    EXPECT_TRUE(has_line(s.array, line)) << line << "\n" << s.array;
  }
  EXPECT_TRUE(has_line(s.array,
                       "exec '/opt/granary/bin/granary' sweep '/home/a/my specs/it'\\''s.yaml' --out "
                       "'/scratch/smoke/shards/'\"$SLURM_ARRAY_TASK_ID\" --shard \"$SLURM_ARRAY_TASK_ID/3\" "
                       "--jobs 2 --resume --quiet"))
      << s.array;
}

TEST(SlurmJobTest, TheMergeTakesEveryShardIntoTheStudyDirectoryAndSummarisesIt) {
  const SlurmScripts s = slurm_scripts("smoke", kPaths, three_tasks());
  EXPECT_TRUE(has_line(s.merge, "#SBATCH --job-name=granary-smoke-merge"));
  EXPECT_TRUE(has_line(s.merge, "#SBATCH --partition=debug"));
  EXPECT_TRUE(has_line(s.merge, "#SBATCH --output=/scratch/smoke/slurm/logs/merge_%j.out"));
  EXPECT_FALSE(has_line(s.merge, "#SBATCH --array=1-3"));
  EXPECT_TRUE(has_line(s.merge,
                       "'/opt/granary/bin/granary' merge '/scratch/smoke/shards/1' '/scratch/smoke/shards/2' "
                       "'/scratch/smoke/shards/3' --out '/scratch/smoke'"))
      << s.merge;
  EXPECT_TRUE(has_line(s.merge, "'/opt/granary/bin/granary' summarize '/scratch/smoke'"));
  EXPECT_TRUE(has_line(s.submit, "array=$(sbatch --parsable '/scratch/smoke/slurm'/array.sbatch)"));
  EXPECT_TRUE(has_line(
      s.submit, "merge=$(sbatch --parsable --dependency=afterok:\"$array\" '/scratch/smoke/slurm'/merge.sbatch)"));
}

TEST(SlurmJobTest, ADefaultPartitionWritesNoPartitionLine) {
  SlurmSettings s = three_tasks();
  s.partition.clear();
  EXPECT_EQ(slurm_scripts("smoke", kPaths, s).array.find("--partition"), std::string::npos);
}

// bash reads the task's command line as the tests above spell it: the arguments granary gets.
TEST(SlurmJobTest, BashGivesTheTaskItsShardAndStore) {
  testing::ScratchDir scratch("granary_slurm_job");
  const std::string fake = scratch.file("fake granary");
  std::ofstream(fake) << "#!/bin/bash\nprintf '%s\\n' \"$@\" > \"$(dirname \"$0\")/args\"\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  const SlurmScripts s = slurm_scripts("smoke", {fake, kPaths.spec, kPaths.out}, three_tasks());
  const std::string dir = write_slurm_scripts(s, scratch.dir());
  EXPECT_TRUE(std::filesystem::is_directory(scratch.file("slurm/logs")));
  ASSERT_EQ(dir, scratch.file("slurm/submit.sh"));
  ASSERT_EQ(std::system(("SLURM_ARRAY_TASK_ID=2 bash " + scratch.file("slurm/array.sbatch")).c_str()), 0);
  std::ifstream in(scratch.file("args"));
  std::ostringstream args;
  args << in.rdbuf();
  EXPECT_EQ(args.str(),
            "sweep\n/home/a/my specs/it's.yaml\n--out\n/scratch/smoke/shards/2\n--shard\n2/3\n--jobs\n2\n--resume\n"
            "--quiet\n");
}

TEST(SlurmJobTest, SettingsThatCannotBeAnSbatchLineAreRejected) {
  const auto error_of = [](SlurmSettings s, const std::string& out = "/scratch/smoke") {
    return testing::config_error_of([&] { slurm_scripts("smoke", {"/g", "/s.yaml", out}, s); });
  };
  SlurmSettings s = three_tasks();
  s.tasks = 0;
  EXPECT_EQ(error_of(s), "--tasks: expected at least 1");
  s = three_tasks();
  s.time = "1 hour";
  EXPECT_EQ(error_of(s), "--time: expected one word without spaces, got '1 hour'");
  s = three_tasks();
  s.memory = "";
  EXPECT_EQ(error_of(s), "--mem: expected one word without spaces, got ''");
  s = three_tasks();
  s.extra_flags = {"account=grain"};
  EXPECT_EQ(error_of(s), "--sbatch-flag: expected an option, got 'account=grain'");
  s = three_tasks();
  s.extra_flags = {"--account=grain\n#SBATCH --array=1-99"};
  EXPECT_NE(error_of(s).find("--sbatch-flag: expected one word without spaces"), std::string::npos);
  EXPECT_EQ(error_of(three_tasks(), "/scratch/my study"),
            "--out: expected one word without spaces, got '/scratch/my study'");
}

}  // namespace
}  // namespace granary::studies
