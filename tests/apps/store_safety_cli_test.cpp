// Stores that know what they hold, from the command line: readers change no byte, different
// sweeps do not merge, two sweeps never write one store, and every broken store is one line.
#include <sqlite3.h>
#include <sys/stat.h>

#include <vector>

#include "quick_study.hpp"

namespace {

using namespace granary::testing;

class StoreSafetyTest : public QuickStudyTest {};

TEST_F(StoreSafetyTest, ReadersLeaveAStoreByteIdenticalAndReadAReadOnlyOne) {
  ASSERT_EQ(sweep(path("s")).exit_code, 0);
  const std::string before = slurp(dir / "s" / "results.sqlite");
  const Outcome summary = granary("summarize " + path("s"));
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  const Outcome check = granary("check " + path("s") + " --baseline " + sweep_baseline());
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(slurp(dir / "s" / "results.sqlite"), before);  // cmp: not a byte changed
  EXPECT_FALSE(fs::exists(dir / "s" / "results.sqlite-wal"));
  EXPECT_FALSE(fs::exists(dir / "s" / "results.sqlite-shm"));

  fs::permissions(dir / "s" / "results.sqlite", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  EXPECT_EQ(granary("summarize " + path("s")).exit_code, 0);
  EXPECT_EQ(granary("check " + path("s") + " --baseline " + sweep_baseline()).exit_code, 0);
  EXPECT_EQ(slurp(dir / "s" / "results.sqlite"), before);
}

TEST_F(StoreSafetyTest, TheMergeOfTwoDifferentSweepsIsRefusedOnOneLineNamingBoth) {
  write_spec("other.yaml", "other", "[3]");
  ASSERT_EQ(sweep(path("a")).exit_code, 0);
  ASSERT_EQ(sweep(path("b"), "", "other.yaml").exit_code, 0);
  const Outcome r = granary("merge " + path("a") + " " + path("b") + " --out " + path("m"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(path("a") + "/results.sqlite"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path("b") + "/results.sqlite"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fingerprints differ"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m"));  // every input is checked before the output is made
}

TEST_F(StoreSafetyTest, DuplicateSeedsAndCellsAreRejectedBeforeAnythingRuns) {
  write_spec("twice.yaml", "twice", "[1, 1]");
  Outcome r = sweep(path("o"), "", "twice.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "granary: " + path("twice.yaml") + ":3: seeds: expected distinct seeds, got 1 twice\n");
  write("cells.yaml", "experiment: quick.yaml\ngrid:\n  pipeline.voxel_leaf_m: [0.1, 0.1]\n");
  r = sweep(path("o"), "", "cells.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

// Started together, one of two sweeps takes the store's lock and the other is refused: by the
// lock while the first runs, or by the store it finds when the first has ended.
TEST_F(StoreSafetyTest, TwoSweepsStartedTogetherIntoOneOutNeverBothRun) {
  // One trial that ends at once (too few points for the pipeline, a stored result): 20 races stay quick.
  write("tiny.yaml", "pattern: spinning\nelevations_deg: [-5, 0, 5]\ncolumns: 90\n");
  write("fails.yaml",
        "sensors:\n  - {name: top, model: tiny.yaml}\n  - {name: front, model: tiny.yaml, xyz_m: [0.7, 0, 1.0]}\n"
        "pipeline: {methods: [icp], primary_method: icp, reference: top, crop: none, min_points: 100000}\n");
  write("one.yaml", "name: one\nexperiment: fails.yaml\nseeds: 1\n");
  for (int i = 0; i < 20; ++i) {
    const std::string out = path("race" + std::to_string(i));
    const std::string one = std::string(GRANARY_BINARY) + " sweep " + path("one.yaml") + " --out " + out + " --quiet";
    const std::string script = "(" + one + " > /dev/null 2> " + out + ".e1; echo $? > " + out + ".r1) & (" + one +
                               " > /dev/null 2> " + out + ".e2; echo $? > " + out + ".r2) & wait";
    ASSERT_EQ(std::system(("sh -c '" + script + "'").c_str()), 0);
    const int r1 = std::stoi(slurp(out + ".r1"));
    const int r2 = std::stoi(slurp(out + ".r2"));
    EXPECT_EQ((r1 == 0) + (r2 == 0), 1) << "try " << i << ": exits " << r1 << " and " << r2;
    EXPECT_EQ(std::max(r1, r2), 2) << slurp(out + ".e1") << slurp(out + ".e2");
    EXPECT_EQ(lines(slurp(out + (r1 == 0 ? ".e2" : ".e1"))), 1);
  }
}

// A store granary cannot use, made by hand in DIR/results.sqlite from a good one.
struct BrokenStore {
  std::string name;
  void (*make)(const fs::path& good, const fs::path& store);
  std::string says;  // in the one line, after the store's path
};

void overwrite(const fs::path& store, std::size_t from, std::size_t to, char byte) {
  std::string bytes = slurp(store);
  for (std::size_t i = from; i < std::min(to, bytes.size()); ++i) bytes[i] = byte;
  std::ofstream(store, std::ios::binary) << bytes;
}

void run_sql(const fs::path& store, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(store.string().c_str(), &db);
  sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  sqlite3_close(db);
}

const std::vector<BrokenStore> kBrokenStores = {
    {"empty", [](const fs::path&, const fs::path& s) { std::ofstream{s}; }, "not a granary results store"},
    {"text", [](const fs::path&, const fs::path& s) { std::ofstream(s) << std::string(200, 'x'); },
     "not a granary results store (not an SQLite database)"},
    {"foreign", [](const fs::path&, const fs::path& s) { run_sql(s, "CREATE TABLE songs(title TEXT);"); },
     "not a granary results store"},
    {"corrupt",
     [](const fs::path& good, const fs::path& s) {
       fs::copy_file(good, s);
       overwrite(s, 4096, 8192, '\xff');
     },
     "the results store is corrupt"},
    {"truncated",
     [](const fs::path& good, const fs::path& s) {
       fs::copy_file(good, s);
       fs::resize_file(s, fs::file_size(s) / 2);
     },
     "the results store is truncated"},
    {"bad total",
     [](const fs::path& good, const fs::path& s) {
       fs::copy_file(good, s);
       run_sql(s, "UPDATE meta SET value = 'many' WHERE key = 'trials_total';");
     },
     "meta.trials_total: expected a count of trials, got 'many'"},
    {"bad fields",
     [](const fs::path& good, const fs::path& s) {
       fs::copy_file(good, s);
       run_sql(s, "UPDATE meta SET value = '{' WHERE key = 'swept_fields';");
     },
     "meta.swept_fields: expected a JSON list of field names"},
};

TEST_F(StoreSafetyTest, EveryBrokenStoreIsOneLineNamingItAndExitTwo) {
  ASSERT_EQ(sweep(path("good")).exit_code, 0);
  const fs::path good = dir / "good" / "results.sqlite";
  for (const auto& broken : kBrokenStores) {
    const fs::path d = dir / ("broken_" + std::to_string(&broken - kBrokenStores.data()));
    fs::create_directories(d);
    broken.make(good, d / "results.sqlite");
    const std::string before = slurp(d / "results.sqlite");
    for (const std::string& command :
         {"summarize " + d.string(), "check " + d.string() + " --baseline " + sweep_baseline(),
          "merge " + d.string() + " --out " + (d / "merged").string(),
          "sweep " + path("spec.yaml") + " --out " + d.string() + " --resume --quiet"}) {
      const Outcome r = granary(command);
      EXPECT_EQ(r.exit_code, 2) << broken.name << ": " << command << "\n" << r.err;
      EXPECT_EQ(r.err.rfind("granary: " + (d / "results.sqlite").string() + ": " + broken.says, 0), 0u)
          << broken.name << ": " << command << "\n"
          << r.err;
      EXPECT_EQ(lines(r.err), 1) << broken.name << ": " << command << "\n" << r.err;
    }
    EXPECT_EQ(slurp(d / "results.sqlite"), before) << broken.name << ": a reader or a refused writer changed it";
    EXPECT_FALSE(fs::exists(d / "merged" / "results.sqlite")) << broken.name;
  }
}

TEST_F(StoreSafetyTest, AStoreLockedByAnotherProcessIsOneLineAndExitTwo) {
  ASSERT_EQ(sweep(path("s")).exit_code, 0);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "s" / "results.sqlite").string().c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "BEGIN EXCLUSIVE;", nullptr, nullptr, nullptr), SQLITE_OK);
  for (const std::string& command : {"summarize " + path("s"), "merge " + path("s") + " --out " + path("m")}) {
    const Outcome r = granary(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err, "granary: " + path("s") + "/results.sqlite: the results store is locked by another process\n")
        << command;
  }
  sqlite3_exec(db, "ROLLBACK;", nullptr, nullptr, nullptr);
  sqlite3_close(db);
}

}  // namespace
