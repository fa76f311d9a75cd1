// `granary sweep --slurm` from the command line: the scripts it writes, --submit against a
// stand-in sbatch that records its arguments, and options refused in one line.
#include <cstdlib>

#include "cli_fixture.hpp"

namespace {

using namespace granary::testing;

const char* const kSpec =
    "name: four\nexperiment: default\noverrides:\n  pipeline: {methods: [gicp]}\nseeds: 2\n"
    "grid:\n  pipeline.voxel_leaf_m: [0.1, 0.2]\n";

TEST_F(CliTest, SlurmWritesTheArrayTheMergeAndTheSubmitScript) {
  write("spec.yaml", kSpec);
  const Outcome r = granary("sweep spec.yaml --out study --slurm --tasks 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(2 tasks, 4 trials)"), std::string::npos) << r.out;
  const std::string array = slurp(dir / "study" / "slurm" / "array.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=1-2\n"), std::string::npos) << array;
  // Absolute paths: the task starts wherever the cluster puts it.
  EXPECT_NE(array.find(" sweep '" + path("spec.yaml") + "' --out '" + path("study") + "/shards/'"), std::string::npos)
      << array;
  EXPECT_TRUE(fs::is_directory(dir / "study" / "slurm" / "logs"));
  EXPECT_FALSE(fs::exists(dir / "study" / "results.sqlite"));  // nothing ran here
}

TEST_F(CliTest, SubmitSendsTheMergeAfterTheArray) {
  write("spec.yaml", kSpec);
  fs::create_directories(dir / "bin");
  // Job 41 for the array (as "id;cluster", as --parsable prints on a federation), 42 for the merge.
  write("bin/sbatch", "#!/bin/bash\necho \"$*\" >> \"" + path("sbatch.calls") + "\"\nif [ -e \"" + path("one") +
                          "\" ]; then echo 42; else touch \"" + path("one") + "\"; echo '41;main'; fi\n");
  fs::permissions(dir / "bin" / "sbatch", fs::perms::owner_all);
  const std::string old_path = std::getenv("PATH");
  setenv("PATH", (path("bin") + ":" + old_path).c_str(), 1);
  const Outcome r = granary("sweep spec.yaml --out study --slurm --tasks 2 --submit");
  setenv("PATH", old_path.c_str(), 1);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("granary: submitted array job 41 and merge job 42"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir / "sbatch.calls"), "--parsable " + path("study") + "/slurm/array.sbatch\n--parsable " +
                                             "--dependency=afterok:41 " + path("study") + "/slurm/merge.sbatch\n");
}

TEST_F(CliTest, SlurmOptionsThatCannotWorkAreOneLineAndExitTwo) {
  write("spec.yaml", kSpec);
  for (const std::string& args : {std::string("--slurm --tasks 5"), std::string("--slurm --time '1 h'"),
                                  std::string("--slurm --shard 1/2"), std::string("--tasks 2")}) {
    const Outcome r = granary("sweep spec.yaml --out study " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_NE(granary("sweep spec.yaml --out study --slurm --tasks 5")
                .err.find("--tasks: expected at most the 4 trials of spec.yaml, got 5"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "study" / "slurm" / "array.sbatch"));
}

}  // namespace
