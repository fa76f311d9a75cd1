// One tiny real sweep (two trials of GICP on the default experiment, one of which cannot run)
// into a scratch directory: what it stores, and what a resume, a shard or another spec do then.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../config_error_of.hpp"
#include "granary/studies/results_store.hpp"
#include "granary/studies/sweep.hpp"
#include "granary/studies/sweep_summary.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

// Cell 1 asks for more points than the clouds hold: its trial ends with an error.
const char* const kTinySpec =
    "name: tiny\noverrides:\n  pipeline: {methods: [gicp]}\ngrid:\n  pipeline.min_points: [100, 50000000]\n";

SweepOptions quiet(bool resume = false) {
  SweepOptions o;
  o.jobs = 2;
  o.resume = resume;
  o.quiet = true;
  return o;
}

TEST(SweepRunnerTest, StoresEveryTrialAndAResumeRunsNothing) {
  testing::ScratchDir scratch;
  const SweepSpec spec = parse_sweep_spec(kTinySpec, "tiny.yaml", ".");
  const SweepRunSummary first = run_sweep(spec, scratch.dir(), quiet());
  EXPECT_EQ(first.total, 2u);
  EXPECT_EQ(first.skipped, 0u);
  EXPECT_EQ(first.finished, 2u);
  EXPECT_EQ(first.failed, 1u);

  {
    const ResultsStore store(scratch.store(), StoreAccess::kReadOnly);
    EXPECT_EQ(store.meta("name"), "tiny");
    EXPECT_EQ(store.meta("spec"), "tiny.yaml");
    EXPECT_EQ(store.meta("fingerprint"), spec.fingerprint());
    EXPECT_EQ(store.meta("trials_total"), "2");
    EXPECT_EQ(nlohmann::json::parse(store.meta("cells")),
              (nlohmann::json{"pipeline.min_points=100", "pipeline.min_points=50000000"}));
    EXPECT_EQ(nlohmann::json::parse(store.meta("swept_fields")), nlohmann::json{"pipeline.min_points"});

    const std::vector<StoredTrial> trials = store.trials();
    ASSERT_EQ(trials.size(), 2u);
    EXPECT_EQ(trials[0].trial, "c0-s1");
    EXPECT_EQ(trials[0].status, "ok");
    EXPECT_EQ(nlohmann::json::parse(trials[0].params), (nlohmann::json{{"pipeline.min_points", 100.0}}));
    EXPECT_GT(trials[0].wall_ms, 0.0);
    EXPECT_EQ(trials[1].trial, "c1-s1");
    EXPECT_EQ(trials[1].status, "error");
    EXPECT_NE(trials[1].error.find("minimum 50000000"), std::string::npos) << trials[1].error;

    // The trial that ran registered each of the two other sensors to the reference, once (GICP only).
    const std::vector<StoredResult> results = store.results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].sensor, "front");
    EXPECT_EQ(results[1].sensor, "rear");
    for (const StoredResult& r : results) {
      EXPECT_EQ(r.trial, "c0-s1");
      EXPECT_EQ(r.method, "gicp");
      EXPECT_EQ(r.target, "top");
      EXPECT_TRUE(std::isfinite(r.rotation_error_deg));
      EXPECT_TRUE(std::isfinite(r.translation_error_m));
    }
  }

  const SweepRunSummary resumed = run_sweep(spec, scratch.dir(), quiet(true));
  EXPECT_EQ(resumed.total, 2u);
  EXPECT_EQ(resumed.skipped, 2u);
  EXPECT_EQ(resumed.finished, 0u);
  EXPECT_EQ(ResultsStore(scratch.store(), StoreAccess::kReadOnly).trial_count(), 2u);

  // Shard 2 of 2 holds the second trial only, already stored.
  SweepOptions shard = quiet(true);
  shard.shard_index = 2;
  shard.shard_count = 2;
  const SweepRunSummary second_half = run_sweep(spec, scratch.dir(), shard);
  EXPECT_EQ(second_half.total, 1u);
  EXPECT_EQ(second_half.skipped, 1u);
  EXPECT_EQ(second_half.finished, 0u);

  // Without --resume the store is refused; with it, a store of another spec is.
  EXPECT_EQ(testing::config_error_of([&] { run_sweep(spec, scratch.dir(), quiet()); }),
            scratch.store() + ": a results store is already here (pass --resume to complete it, or another --out)");
  const SweepSpec other = parse_sweep_spec(std::string(kTinySpec) + "seeds: 2\n", "other.yaml", ".");
  EXPECT_EQ(testing::config_error_of([&] { run_sweep(other, scratch.dir(), quiet(true)); }),
            scratch.store() + ": was made by another sweep spec (its trials differ from other.yaml's)");
  EXPECT_EQ(ResultsStore(scratch.store(), StoreAccess::kReadOnly).trial_count(), 2u);
}

TEST(SweepRunnerTest, BadOptionsAreRejectedBeforeAnythingIsWritten) {
  testing::ScratchDir scratch;
  const SweepSpec spec = parse_sweep_spec(kTinySpec, "tiny.yaml", ".");
  SweepOptions no_jobs = quiet();
  no_jobs.jobs = 0;
  EXPECT_EQ(testing::config_error_of([&] { run_sweep(spec, scratch.dir(), no_jobs); }), "--jobs: expected at least 1");
  SweepOptions bad_shard = quiet();
  bad_shard.shard_index = 3;
  bad_shard.shard_count = 2;
  EXPECT_EQ(testing::config_error_of([&] { run_sweep(spec, scratch.dir(), bad_shard); }),
            "--shard: expected I/N with 1 <= I <= N");
  EXPECT_FALSE(std::filesystem::exists(scratch.store()));
}

// A pose-only study stores the same pose errors as the full one and no point-to-plane error
// (NULL, not zero), and its store and summary say what it computed.
TEST(SweepRunnerTest, APoseOnlyStudyStoresItsPoseErrorsAndNoMore) {
  testing::ScratchDir full_dir("granary_studies_full");
  testing::ScratchDir lean_dir("granary_studies_lean");
  const std::string one_trial = "name: one\noverrides:\n  pipeline: {methods: [gicp]}\n";
  run_sweep(parse_sweep_spec(one_trial, "one.yaml", "."), full_dir.dir(), quiet());
  run_sweep(parse_sweep_spec(one_trial + "evaluation: [pose]\n", "one.yaml", "."), lean_dir.dir(), quiet());
  const ResultsStore full(full_dir.store(), StoreAccess::kReadOnly);
  const ResultsStore lean(lean_dir.store(), StoreAccess::kReadOnly);
  EXPECT_EQ(
      nlohmann::json::parse(full.meta("evaluation")),
      (nlohmann::json{"pose", "point_to_plane", "accuracy_bound", "planar_consistency", "map_quality", "fixed_point"}));
  EXPECT_EQ(nlohmann::json::parse(lean.meta("evaluation")), nlohmann::json{"pose"});
  const std::vector<StoredResult> a = full.results();
  const std::vector<StoredResult> b = lean.results();
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].rotation_error_deg, b[i].rotation_error_deg);
    EXPECT_EQ(a[i].translation_error_m, b[i].translation_error_m);
    EXPECT_EQ(a[i].converged, b[i].converged);
    EXPECT_TRUE(std::isfinite(a[i].point_to_plane_error_m));
    EXPECT_TRUE(std::isnan(b[i].point_to_plane_error_m));
  }
  const SweepSummary summary = summarize_sweep(lean_dir.dir());
  EXPECT_EQ(summary.evaluation, std::vector<std::string>{"pose"});
  EXPECT_NE(summary_table(summary).find("Metrics computed: pose\n"), std::string::npos);
  EXPECT_TRUE(std::isnan(summary.rows.at(0).point_to_plane_median_m));
}

}  // namespace
}  // namespace granary::studies
