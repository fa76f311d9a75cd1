#include "granary/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../config_error_of.hpp"
#include "../temp_path.hpp"

namespace granary::core {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  fs::path dir = testing::unique_temp_path("granary_atomic");
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {})); }
};

TEST_F(AtomicFileTest, ReplacesAFileWholeAndLeavesNoTemporary) {
  const std::string path = (dir / "report.json").string();
  write_file_atomically(path, "old\n");
  write_file_atomically(path, "new\n");
  EXPECT_EQ(text_of(path), "new\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, AWriterThatFailsLeavesTheOldFileAndNothingElse) {
  const std::string path = (dir / "cloud.pcd").string();
  write_file_atomically(path, "old\n");
  EXPECT_THROW(write_file_atomically(path,
                                     [](const std::string& temp) {
                                       std::ofstream(temp) << "half a clo";
                                       throw std::runtime_error("the library gave up");
                                     }),
               std::runtime_error);
  EXPECT_EQ(text_of(path), "old\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, AWriteIntoAMissingDirectoryIsAnErrorNamingThePath) {
  const std::string path = (dir / "gone" / "report.md").string();
  try {
    write_file_atomically(path, "text");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write (", 0), 0u) << e.what();
  }
}

TEST_F(AtomicFileTest, OutputsOfACommandThatFailsAreRemovedAndOfOneThatEndsKept) {
  {
    OutputFiles files(dir.string());
    write_file_atomically(files.path("a.txt"), "a");
    write_file_atomically(files.path("b.txt"), "b");
  }
  EXPECT_EQ(entries(), 0u);
  {
    OutputFiles files(dir.string());
    write_file_atomically(files.path("a.txt"), "a");
    files.commit();
  }
  EXPECT_EQ(text_of(dir / "a.txt"), "a");
}

TEST_F(AtomicFileTest, AnOutThatIsAFileIsRefusedAndOneStillToBeMadeIsNotMadeYet) {
  const std::string file = (dir / "plain").string();
  std::ofstream(file) << "x";
  EXPECT_EQ(testing::config_error_of([&] { require_writable_directory(file, "--out"); }),
            "--out: expected a directory, '" + file + "' is a file");
  EXPECT_EQ(testing::config_error_of([&] { require_writable_directory(file + "/sub", "--out"); }),
            "--out: expected a directory, '" + file + "' is a file");
  require_writable_directory((dir / "new" / "deeper").string(), "--out");
  EXPECT_EQ(entries(), 1u);  // nothing made: no --out yet, and the probe is gone
}

}  // namespace
}  // namespace granary::core
