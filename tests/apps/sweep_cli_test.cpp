// Studies from the command line: a killed sweep resumes to exactly the uninterrupted rows, shards
// union to the whole, job counts do not change a number, and the regression gate catches a
// doctored report.
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixture.hpp"
#include "granary/core/config_error.hpp"
#include "granary/studies/results_store.hpp"
#include "granary/studies/sweep_summary.hpp"

namespace {

using namespace granary::testing;
using granary::studies::ResultsStore;
using granary::studies::StoreAccess;

// Every stored metric of a sweep, keyed by trial, sensor and method.
std::map<std::string, std::string> rows_of(const fs::path& dir) {
  ResultsStore store((dir / "results.sqlite").string(), StoreAccess::kReadOnly);
  std::map<std::string, std::string> rows;
  for (const auto& r : store.results()) {
    char text[256];
    std::snprintf(text, sizeof text, "%d %.17g %.17g %.17g", r.converged, r.rotation_error_deg, r.translation_error_m,
                  r.point_to_plane_error_m);
    EXPECT_TRUE(rows.emplace(r.trial + " " + r.sensor + " " + r.method, text).second) << "duplicate " << r.trial;
  }
  return rows;
}

class SweepCliTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    write("spec.yaml",
          "name: test\nexperiment: default\noverrides:\n  pipeline: {methods: [gicp]}\nseeds: 3\n"
          "grid:\n  pipeline.voxel_leaf_m: [0.1, 0.2]\n");
  }
  Outcome sweep(const std::string& out, const std::string& extra = "") const {
    return granary("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / out).string() + " --quiet " + extra);
  }
};

TEST_F(SweepCliTest, AKilledSweepResumesToExactlyTheUninterruptedRows) {
  ASSERT_EQ(sweep("whole", "--jobs 2").exit_code, 0);
  const auto whole = rows_of(dir / "whole");
  ASSERT_EQ(whole.size(), 12u);  // 6 trials x 2 sensors

  // Start the same sweep in the background and SIGKILL it once two trials are stored.
  const fs::path pid_file = dir / "pid";
  const std::string cmd = "sh -c '" + std::string(GRANARY_BINARY) + " sweep " + (dir / "spec.yaml").string() +
                          " --out " + (dir / "killed").string() + " --quiet --jobs 1 > /dev/null 2>&1 & echo $! > " +
                          pid_file.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  pid_t pid = 0;
  for (int i = 0; i < 100 && pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream(pid_file) >> pid;
  }
  ASSERT_GT(pid, 0);
  std::size_t stored = 0;
  for (int i = 0; i < 1200 && stored < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!fs::exists(dir / "killed" / "results.sqlite")) continue;
    try {
      stored = ResultsStore((dir / "killed" / "results.sqlite").string(), StoreAccess::kReadOnly).trial_count();
    } catch (const std::exception&) {
    }
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::size_t at_kill =
      ResultsStore((dir / "killed" / "results.sqlite").string(), StoreAccess::kReadOnly).trial_count();
  ASSERT_GE(at_kill, 2u);
  ASSERT_LT(at_kill, 6u) << "the sweep finished before it could be killed";

  // Summarize says the store is partial; without --resume the store is not touched.
  const Outcome partial = granary("summarize " + (dir / "killed").string());
  EXPECT_EQ(partial.exit_code, 0) << partial.err;
  EXPECT_NE(partial.out.find("of 6 trials finished (partial"), std::string::npos) << partial.out;
  const Outcome refused = sweep("killed");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;

  const Outcome resumed = sweep("killed", "--resume --jobs 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(
      resumed.out.find(std::to_string(6 - at_kill) + " trials run, " + std::to_string(at_kill) + " already stored"),
      std::string::npos)
      << resumed.out;
  EXPECT_EQ(rows_of(dir / "killed"), whole);
}

TEST_F(SweepCliTest, ShardsUnionToTheWholeSweepAndJobsDoNotChangeNumbers) {
  ASSERT_EQ(sweep("jobs1", "--jobs 1").exit_code, 0);
  for (int i = 1; i <= 3; ++i) {
    const Outcome r = sweep("shard" + std::to_string(i), "--jobs 2 --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("2 trials run"), std::string::npos) << r.out;
  }
  const Outcome merged = granary("merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() + " " +
                                 (dir / "shard3").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("6 trials added, 6 in all"), std::string::npos) << merged.out;
  // The shards ran with 2 jobs, the whole with 1: the same numbers, bit for bit.
  EXPECT_EQ(rows_of(dir / "merged"), rows_of(dir / "jobs1"));

  const Outcome s = granary("summarize " + (dir / "merged").string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("6 of 6 trials finished"), std::string::npos) << s.out;
  EXPECT_TRUE(fs::exists(dir / "merged" / "summary.csv"));
  EXPECT_TRUE(fs::exists(dir / "merged" / "summary.md"));
  EXPECT_EQ(lines(slurp(dir / "merged" / "summary.csv")), 1 + 2 * 2);  // header + cells x sensors

  EXPECT_EQ(sweep("bad", "--shard 4/3").exit_code, 2);
  EXPECT_EQ(sweep("bad", "--shard x").exit_code, 2);
}

TEST_F(SweepCliTest, SummarizeSaysWhenThereIsNothing) {
  Outcome r = granary("summarize " + (dir / "nothing").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no results store here"), std::string::npos) << r.err;
  fs::create_directories(dir / "empty");
  { ResultsStore store((dir / "empty" / "results.sqlite").string(), StoreAccess::kReadWrite); }
  r = granary("summarize " + (dir / "empty").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds no finished trial yet"), std::string::npos) << r.err;
}

TEST_F(SweepCliTest, BadSpecIsOneLineNamingTheField) {
  write("bad.yaml", "seeds: 2\ngrid:\n  pipeline.voxel_leaf_m: [0.1, -1]\n");
  Outcome r = granary("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("pipeline.voxel_leaf_m: expected a positive number"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
  write("bad2.yaml", "grid: {pipeline.voxel_leaf_m: [0.1]}\nrandom: {samples: 2}\n");
  r = granary("sweep " + (dir / "bad2.yaml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("random: expected either grid or random"), std::string::npos) << r.err;
}

TEST_F(CliTest, CheckPassesOnTheBaselineAndFailsOnADoctoredReport) {
  const std::string baseline = std::string(GRANARY_SOURCE_DIR) + "/experiments/baselines/default.json";
  ASSERT_EQ(granary("run --out " + (dir / "run").string()).exit_code, 0);
  Outcome r = granary("check " + (dir / "run").string() + " --baseline " + baseline);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("REGRESSION"), std::string::npos) << r.out;

  auto report = nlohmann::json::parse(slurp(dir / "run" / "report.json"));
  for (auto& row : report["results"]) {
    if (row["sensor"] == "rear" && row["method"] == "gicp") row["rotation_error_deg"] = 3.0;
  }
  std::ofstream(dir / "doctored.json") << report.dump();
  r = granary("check " + (dir / "doctored.json").string() + " --baseline " + baseline);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("REGRESSION rear gicp rotation_error_deg: 3 > baseline"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tolerance"), std::string::npos) << r.out;

  write("bad_baseline.json", "{\"checks\": [{\"sensor\": \"rear\"}]}");
  r = granary("check " + (dir / "run").string() + " --baseline " + (dir / "bad_baseline.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad_baseline.json: checks[0]: expected"), std::string::npos) << r.err;
}

}  // namespace
