// Disk full, for real: each command writes onto a small tmpfs the test mounts, at sizes from far
// too small to just too small, and once with room. A command that fails leaves no output or a
// whole one, exits non-zero, and `granary check` never passes what it left.
#include <sys/mount.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "granary/studies/results_store.hpp"
#include "quick_study.hpp"

namespace {

using namespace granary::testing;
using granary::studies::ResultsStore;
using granary::studies::StoreAccess;

std::uintmax_t bytes_under(const fs::path& d) {
  std::uintmax_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(d)) n += e.is_regular_file() ? e.file_size() : 0;
  return n;
}

std::vector<std::string> files_under(const fs::path& d) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), d).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The sizes of a disk-full table: far too small, half, nine tenths of what the output needs, and
// ample room. Only the last may succeed.
std::vector<std::uintmax_t> disk_sizes(std::uintmax_t needed) {
  return {std::max<std::uintmax_t>(needed / 16, 4096), needed / 2, needed * 9 / 10, needed * 4 + 65536};
}

class DiskFullTest : public QuickStudyTest {
 protected:
  std::vector<fs::path> mounted;
  void TearDown() override {
    for (const auto& m : mounted) ::umount2(m.c_str(), MNT_DETACH);
    QuickStudyTest::TearDown();
  }
  // A fresh tmpfs of BYTES (rounded up to pages) under the test's directory.
  fs::path disk(std::uintmax_t bytes) {
    const fs::path m = dir / ("disk" + std::to_string(mounted.size()));
    fs::create_directories(m);
    const std::string options = "size=" + std::to_string((bytes + 4095) / 4096 * 4096);
    if (::mount("tmpfs", m.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      skip_reason = std::string("cannot mount a tmpfs here (") + std::strerror(errno) + "): needs root";
      return {};
    }
    mounted.push_back(m);
    return m;
  }
  std::string skip_reason;
  std::string check(const fs::path& target, const std::string& baseline) const {
    const Outcome r = granary("check " + target.string() + " --baseline " + baseline);
    return std::to_string(r.exit_code) + " " + r.err;
  }
};

// Away from CI (a developer without root) the test is skipped with its reason; under CI, where
// it is the only proof of the disk-full line of issue 21, it fails instead.
#define DISK_OR_SKIP(var, bytes)                                                        \
  const fs::path var = disk(bytes);                                                     \
  if (var.empty() && std::getenv("CI")) FAIL() << skip_reason << " (CI must run this)"; \
  if (var.empty()) GTEST_SKIP() << skip_reason

TEST_F(DiskFullTest, ARunLeavesAWholeRunOrNoFileAndCheckNeverPassesAFailedOne) {
  ASSERT_EQ(granary("run " + path("quick.yaml") + " --out " + path("roomy")).exit_code, 0);
  const std::vector<std::string> whole = files_under(dir / "roomy");
  const auto sizes = disk_sizes(bytes_under(dir / "roomy"));
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    DISK_OR_SKIP(d, sizes[i]);
    const Outcome r = granary("run " + path("quick.yaml") + " --out " + (d / "out").string());
    const std::string gate = check(d / "out", run_baseline());
    if (i + 1 < sizes.size()) {
      EXPECT_NE(r.exit_code, 0) << sizes[i] << " bytes";
      EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
      EXPECT_EQ(files_under(d), std::vector<std::string>{}) << sizes[i] << " bytes";
      EXPECT_EQ(gate.rfind("1 granary: check fails: ", 0), 0u) << gate;
    } else {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(files_under(d / "out"), whole);
      EXPECT_EQ(gate.rfind("0 ", 0), 0u) << gate;
    }
  }
}

TEST_F(DiskFullTest, ASweepLeavesWholeTrialsOnlyAndCheckNeverPassesAFailedOne) {
  ASSERT_EQ(sweep(path("roomy")).exit_code, 0);
  const auto sizes = disk_sizes(bytes_under(dir / "roomy"));
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    DISK_OR_SKIP(d, sizes[i]);
    const Outcome r = sweep((d / "out").string());
    const std::string gate = check(d / "out", sweep_baseline());
    if (i + 1 == sizes.size()) {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(gate.rfind("0 ", 0), 0u) << gate;
      continue;
    }
    EXPECT_NE(r.exit_code, 0) << sizes[i] << " bytes";
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(gate.rfind("0 ", 0), 0u) << gate;
    if (!fs::exists(d / "out" / "results.sqlite")) continue;
    // Off the full disk (a reader there could not even make its lock file), the store holds
    // whole trials: each with its result row, as a resume would find them.
    const fs::path copy = dir / ("copy" + std::to_string(i));
    fs::create_directories(copy);
    for (const char* f : {"results.sqlite", "results.sqlite-wal"}) {
      if (fs::exists(d / "out" / f)) fs::copy_file(d / "out" / f, copy / f);
    }
    const ResultsStore store((copy / "results.sqlite").string(), StoreAccess::kReadOnly);
    EXPECT_LT(store.trial_count(), 2u);
    EXPECT_EQ(store.results().size(), store.trial_count());
  }
}

TEST_F(DiskFullTest, AMergeWritesTheWholeStoreOrNone) {
  ASSERT_EQ(sweep(path("shard")).exit_code, 0);
  const auto sizes = disk_sizes(bytes_under(dir / "shard"));
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    DISK_OR_SKIP(d, sizes[i]);
    const Outcome r = granary("merge " + path("shard") + " --out " + (d / "out").string());
    if (i + 1 == sizes.size()) {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(check(d / "out", sweep_baseline()).rfind("0 ", 0), 0u);
      continue;
    }
    EXPECT_NE(r.exit_code, 0) << sizes[i] << " bytes";
    EXPECT_EQ(lines(r.err), 1) << r.err;
    // The lock file is all: no store, no temporary one, no journal.
    EXPECT_EQ(files_under(d), std::vector<std::string>{"out/results.sqlite.lock"}) << sizes[i] << " bytes";
  }
}

TEST_F(DiskFullTest, ASummaryIsWrittenWholeOrNotAtAllAndTheStoreIsUntouched) {
  write("grid.yaml",
        "name: grid\nexperiment: quick.yaml\nseeds: 1\ngrid:\n  pipeline.registration.max_iterations: [5, 10]\n");
  ASSERT_EQ(sweep(path("s"), "", "grid.yaml").exit_code, 0);
  const std::string store = slurp(dir / "s" / "results.sqlite");
  ASSERT_EQ(granary("summarize " + path("s")).exit_code, 0);
  const std::uintmax_t outputs =
      bytes_under(dir / "s") - store.size() - fs::file_size(dir / "s" / "results.sqlite.lock");
  const std::uintmax_t page = 4096;
  const std::uintmax_t stored = (store.size() + page - 1) / page * page + page;  // and the lock file
  for (const std::uintmax_t room : disk_sizes(outputs)) {
    DISK_OR_SKIP(d, stored + room);
    fs::create_directories(d / "s");
    fs::copy_file(dir / "s" / "results.sqlite", d / "s" / "results.sqlite");
    fs::copy_file(dir / "s" / "results.sqlite.lock", d / "s" / "results.sqlite.lock");
    const Outcome r = granary("summarize " + (d / "s").string());
    EXPECT_EQ(slurp(d / "s" / "results.sqlite"), store);
    if (room == disk_sizes(outputs).back()) {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(files_under(d / "s"), files_under(dir / "s"));
      continue;
    }
    EXPECT_NE(r.exit_code, 0) << room << " bytes of room";
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(files_under(d / "s"), (std::vector<std::string>{"results.sqlite", "results.sqlite.lock"}))
        << room << " bytes of room";
  }
}

}  // namespace
