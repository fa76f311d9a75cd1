// granary's promise for bad input, held for every row of tests/malformed/cases.txt: exit code 2,
// one line on stderr that names the file (or option) and the field, no signal, nothing written,
// no library's internal words, and no hang. Each row is NAME<TAB>EXPECTED TEXT<TAB>ARGUMENTS, run
// from a scratch copy of tests/malformed/files/ (tests/malformed/README.md; fuzzers' findings
// become rows there).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace granary::testing {
namespace {

namespace fs = std::filesystem;

struct MalformedCase {
  std::string name;
  std::string expected;  // text the one stderr line must hold: the file or option, or the field
  std::string args;
};

// Shown by name in ctest's list, not as the struct's bytes.
void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.name; }

const fs::path kMalformedDir = fs::path(GRANARY_SOURCE_DIR) / "tests" / "malformed";

std::vector<MalformedCase> read_cases() {
  std::vector<MalformedCase> cases;
  std::ifstream in(kMalformedDir / "cases.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('\t');
    const auto b = line.find('\t', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    cases.push_back({line.substr(0, a), line.substr(a + 1, b - a - 1), line.substr(b + 1)});
  }
  return cases;
}

// Every file under `dir` with its size: what a command that writes nothing leaves unchanged.
std::map<std::string, std::uintmax_t> listing(const fs::path& dir) {
  std::map<std::string, std::uintmax_t> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? e.file_size() : 0;
  }
  return out;
}

class MalformedInputTest : public ::testing::TestWithParam<MalformedCase> {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("granary_malformed_" + GetParam().name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(kMalformedDir / "files", dir / "work", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir); }
};

// Under the sanitizers every command runs several times slower; a hang is still a hang.
#ifdef GRANARY_SANITIZED
constexpr int kTimeoutS = 30;
#else
constexpr int kTimeoutS = 5;
#endif

TEST_P(MalformedInputTest, IsOneLineExitTwoNothingWrittenNoSignal) {
  const MalformedCase& c = GetParam();
  const fs::path work = dir / "work";
  const auto before = listing(work);
  // `timeout -s KILL` so that a hang ends as a signal, which the checks below report.
  const std::string cmd = "cd '" + work.string() + "' && timeout -s KILL " + std::to_string(kTimeoutS) + " " +
                          std::string(GRANARY_BINARY) + " " + c.args + " > '" + (dir / "stdout").string() + "' 2> '" +
                          (dir / "stderr").string() + "'";
  const int status = std::system(cmd.c_str());
  const std::string err = slurp(dir / "stderr");
  ASSERT_TRUE(WIFEXITED(status)) << c.args << ": no normal exit";
  const int code = WEXITSTATUS(status);
  EXPECT_NE(code, 128 + 9) << c.args << ": killed after " << kTimeoutS << " s (a hang)";
  EXPECT_EQ(code, 2) << c.args << "\n" << err;
  EXPECT_EQ(lines(err), 1) << c.args << "\n" << err;
  EXPECT_EQ(err.rfind("granary: ", 0), 0u) << err;
  EXPECT_NE(err.find(c.expected), std::string::npos) << c.args << ": expected '" << c.expected << "' in\n" << err;
  for (const char* internal : {"std::", "stoi", "stoul", "stoll", "_M_", "yaml-cpp", "bad_alloc", "bad conversion",
                               "basic_string", "terminate", "Assertion"}) {
    EXPECT_EQ(err.find(internal), std::string::npos) << c.args << ": internal word '" << internal << "' in\n" << err;
  }
  EXPECT_EQ(listing(work), before) << c.args << ": the command wrote or removed files";
}

std::string case_name(const ::testing::TestParamInfo<MalformedCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Table, MalformedInputTest, ::testing::ValuesIn(read_cases()), case_name);

// The table is the Done-when of issue 18: it must not shrink unnoticed (a file that fails to
// parse would otherwise leave zero cases, and zero cases pass).
TEST(MalformedInputTable, HoldsAtLeastSixtyCasesWithUniqueNames) {
  const auto cases = read_cases();
  EXPECT_GE(cases.size(), 60u);
  std::map<std::string, int> seen;
  for (const auto& c : cases) EXPECT_EQ(++seen[c.name], 1) << c.name << " twice";
}

}  // namespace
}  // namespace granary::testing
