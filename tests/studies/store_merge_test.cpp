#include "granary/studies/store_merge.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../config_error_of.hpp"
#include "granary/studies/store_lock.hpp"
#include "hand_filled_store.hpp"

namespace granary::studies {
namespace {

namespace fs = std::filesystem;
using testing::ok_trial;
using testing::report_of;
using testing::ScratchDir;

// A shard's store as granary sweep leaves it: its sweep's fingerprint and one trial per seed.
void fill_shard(const std::string& dir, const std::string& fingerprint, const std::vector<int>& seeds) {
  fs::create_directories(dir);
  ResultsStore store((fs::path(dir) / "results.sqlite").string(), StoreAccess::kReadWrite);
  store.set_meta("fingerprint", fingerprint);
  store.set_meta("name", fingerprint);
  store.set_meta("spec", fingerprint + ".yaml");
  store.set_meta("trials_total", "4");
  for (int seed : seeds) store.add_trial(ok_trial(0, seed, "{}"), report_of({{"front", "gicp", true, 0.1 * seed}}));
}

TEST(StoreMergeTest, ShardsOfOneSweepUnionIntoOneStore) {
  ScratchDir scratch;
  fill_shard(scratch.file("a"), "sweep-1", {1, 3});
  fill_shard(scratch.file("b"), "sweep-1", {2, 4});
  const MergeSummary m = merge_stores({scratch.file("a"), scratch.file("b")}, scratch.file("all"));
  EXPECT_EQ(m.added, 4u);
  EXPECT_EQ(m.total, 4u);
  const ResultsStore merged(scratch.file("all/results.sqlite"), StoreAccess::kReadOnly);
  EXPECT_EQ(merged.results().size(), 4u);
  EXPECT_EQ(merged.meta("fingerprint"), "sweep-1");
  // Merging again into the same --out keeps what is there and adds nothing.
  EXPECT_EQ(merge_stores({scratch.file("b")}, scratch.file("all")).added, 0u);
}

// Trials c0-s1 of two different sweeps are different trials: mixing them would mix cells.
TEST(StoreMergeTest, StoresOfDifferentSweepsAreRefusedBeforeAnythingIsWritten) {
  ScratchDir scratch;
  fill_shard(scratch.file("a"), "sweep-1", {1});
  fill_shard(scratch.file("b"), "sweep-2", {1});
  const std::string error = testing::config_error_of([&] {
    merge_stores({scratch.file("a"), scratch.file("b")}, scratch.file("out"));
  });
  EXPECT_EQ(error.rfind(
                scratch.file("b/results.sqlite") + ": holds another sweep than " + scratch.file("a/results.sqlite"), 0),
            0u)
      << error;
  EXPECT_FALSE(fs::exists(scratch.file("out")));
  // Nor may an input whose meta cannot be trusted reach the output.
  fill_shard(scratch.file("c"), "", {1});
  EXPECT_EQ(testing::config_error_of([&] { merge_stores({scratch.file("c")}, scratch.file("out")); }),
            scratch.file("c/results.sqlite") +
                ": meta.fingerprint: expected the fingerprint of the sweep that made the store, found none");
  EXPECT_FALSE(fs::exists(scratch.file("out")));
}

TEST(StoreLockTest, ASecondWriterIsRefusedNamingTheOwnerAndAdmittedOnceItEnds) {
  ScratchDir scratch;
  {
    const StoreLock owner(scratch.dir());
    EXPECT_EQ(testing::config_error_of([&] { StoreLock second(scratch.dir()); }),
              scratch.store() + ": is being written by another granary process (pid " + std::to_string(::getpid()) +
                  "); wait for it to end, or choose another --out");
  }
  EXPECT_EQ(testing::config_error_of([&] { StoreLock again(scratch.dir()); }), "");
}

}  // namespace
}  // namespace granary::studies
