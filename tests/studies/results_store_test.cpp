#include "granary/studies/results_store.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "../config_error_of.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

using testing::ok_trial;
using testing::report_of;
using testing::ScratchDir;

using testing::kNaN;

TEST(ResultsStoreTest, RoundTripsTrialsAndResults) {
  ScratchDir scratch;
  {
    ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
    StoredTrial late = ok_trial(1, 2, R"({"pipeline.voxel_leaf_m":0.2})");
    late.wall_ms = 812.5;
    store.add_trial(late, report_of({{"rear", "gicp", false, 3.5, 0.25, 0.125, 40.0}}));
    store.add_trial(
        ok_trial(0, 1, R"({"pipeline.voxel_leaf_m":0.1})"),
        report_of({{"front", "gicp", true, 0.5, 0.01, 0.02, 30.0}, {"front", "icp", true, kNaN, 0.03, 0.04, 5.0}}));
    store.add_trial(testing::failed_trial(1, 7, "{}", "too few points"), nullptr);
  }
  const ResultsStore store(scratch.store(), StoreAccess::kReadOnly);  // reopened: everything was committed

  const std::vector<StoredTrial> trials = store.trials();  // by cell, then seed
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].trial, "c0-s1");
  EXPECT_EQ(trials[0].params, R"({"pipeline.voxel_leaf_m":0.1})");
  EXPECT_EQ(trials[1].trial, "c1-s2");
  EXPECT_EQ(trials[1].cell, 1);
  EXPECT_EQ(trials[1].seed, 2u);
  EXPECT_EQ(trials[1].status, "ok");
  EXPECT_DOUBLE_EQ(trials[1].wall_ms, 812.5);
  EXPECT_EQ(trials[2].trial, "c1-s7");
  EXPECT_EQ(trials[2].status, "error");
  EXPECT_EQ(trials[2].error, "too few points");

  const std::vector<StoredResult> results = store.results();  // by cell, seed, sensor, method
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].method, "gicp");
  EXPECT_EQ(results[1].method, "icp");
  EXPECT_TRUE(std::isnan(results[1].rotation_error_deg));  // not finite: stored as NULL, read back as NaN
  EXPECT_DOUBLE_EQ(results[1].translation_error_m, 0.03);
  const StoredResult& rear = results[2];
  EXPECT_EQ(rear.trial, "c1-s2");
  EXPECT_EQ(rear.cell, 1);
  EXPECT_EQ(rear.seed, 2u);
  EXPECT_EQ(rear.sensor, "rear");
  EXPECT_EQ(rear.target, "top");
  EXPECT_EQ(rear.pair_kind, "sparse-dense");
  EXPECT_FALSE(rear.converged);
  EXPECT_DOUBLE_EQ(rear.rotation_error_deg, 3.5);
  EXPECT_DOUBLE_EQ(rear.translation_error_m, 0.25);
  EXPECT_DOUBLE_EQ(rear.point_to_plane_error_m, 0.125);
  EXPECT_DOUBLE_EQ(rear.time_ms, 40.0);
}

TEST(ResultsStoreTest, ReportsItsTrialKeysAndKeepsItsMeta) {
  ScratchDir scratch;
  ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
  EXPECT_TRUE(store.trial_keys().empty());
  EXPECT_EQ(store.meta("name"), "");
  store.add_trial(ok_trial(0, 3, "{}"), report_of({}));
  store.add_trial(ok_trial(2, 1, "{}"), report_of({}));
  EXPECT_EQ(store.trial_keys(), (std::set<std::string>{"c0-s3", "c2-s1"}));
  EXPECT_EQ(store.trial_count(), 2u);
  store.set_meta("name", "first");
  store.set_meta("name", "second");
  EXPECT_EQ(store.meta("name"), "second");
  EXPECT_EQ(ResultsStore(scratch.store(), StoreAccess::kReadOnly).meta("name"), "second");
}

TEST(ResultsStoreTest, ATrialAlreadyStoredIsLeftAsItIs) {
  ScratchDir scratch;
  ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
  store.add_trial(ok_trial(0, 1, "{}"), report_of({{"front", "gicp", true, 0.5, 0.01}}));
  // The same trial again, with other numbers and a row the first did not have.
  store.add_trial(testing::failed_trial(0, 1, "{}", "later"),
                  report_of({{"front", "gicp", false, 9.0, 9.0}, {"rear", "gicp", false, 9.0, 9.0}}));
  ASSERT_EQ(store.trials().size(), 1u);
  EXPECT_EQ(store.trials()[0].status, "ok");
  const auto results = store.results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].sensor, "front");
  EXPECT_DOUBLE_EQ(results[0].rotation_error_deg, 0.5);
}

TEST(ResultsStoreTest, MergeAddsExactlyTheOtherStoresNewTrials) {
  ScratchDir mine("granary_studies_mine");
  ScratchDir theirs("granary_studies_theirs");
  ResultsStore store(mine.store(), StoreAccess::kReadWrite);
  store.set_meta("name", "mine");
  store.add_trial(ok_trial(0, 1, "{}"), report_of({{"front", "gicp", true, 0.5, 0.01}}));
  store.add_trial(testing::failed_trial(0, 2, "{}", "too few points"), nullptr);
  {
    ResultsStore other(theirs.store(), StoreAccess::kReadWrite);
    other.set_meta("name", "theirs");
    other.set_meta("trials_total", "3");
    // c0-s1 and c0-s2 are already here: neither their trial rows nor their results may come over.
    other.add_trial(ok_trial(0, 1, "{}"),
                    report_of({{"front", "gicp", true, 7.0, 7.0}, {"rear", "gicp", true, 7.0, 7.0}}));
    other.add_trial(ok_trial(0, 2, "{}"), report_of({{"front", "gicp", true, 8.0, 8.0}}));
    other.add_trial(ok_trial(1, 1, "{}"), report_of({{"front", "gicp", true, 1.5, 0.02}}));
  }
  EXPECT_EQ(store.merge_from(theirs.store()), 1u);
  EXPECT_EQ(store.trial_keys(), (std::set<std::string>{"c0-s1", "c0-s2", "c1-s1"}));
  EXPECT_EQ(store.trials()[1].status, "error");  // c0-s2 stays as this store had it
  const auto results = store.results();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].trial, "c0-s1");
  EXPECT_DOUBLE_EQ(results[0].rotation_error_deg, 0.5);
  EXPECT_EQ(results[1].trial, "c1-s1");
  EXPECT_DOUBLE_EQ(results[1].rotation_error_deg, 1.5);
  EXPECT_EQ(store.meta("name"), "mine");       // this store's meta wins,
  EXPECT_EQ(store.meta("trials_total"), "3");  // the other's fills the gaps

  EXPECT_EQ(store.merge_from(theirs.store()), 0u);  // a second merge adds nothing
  EXPECT_EQ(store.results().size(), 2u);
}

TEST(ResultsStoreTest, WhatIsNotAStoreIsAnErrorNamingTheFile) {
  ScratchDir scratch;
  const std::string missing = scratch.file("missing.sqlite");
  EXPECT_EQ(testing::config_error_of([&] { ResultsStore(missing, StoreAccess::kReadOnly); }),
            missing + ": no results store here");
  const std::string text = scratch.file("notes.sqlite");
  std::ofstream(text) << "these are not the results you are looking for, not even close to a header\n";
  EXPECT_EQ(testing::config_error_of([&] {
              ResultsStore(text, StoreAccess::kReadOnly);
            }).rfind(text + ": not a granary results store", 0),
            0u);
  ResultsStore store(scratch.store(), StoreAccess::kReadWrite);
  EXPECT_EQ(testing::config_error_of([&] { store.merge_from(missing); }), missing + ": no results store here");
}

}  // namespace
}  // namespace granary::studies
