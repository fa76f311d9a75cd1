// A run says how far it is on a terminal, and only there: under a pseudo-terminal (script(1))
// its stderr shows each stage's progress line; piped, or with --quiet, stderr stays empty.
#include "cli_fixture.hpp"

namespace {

using namespace granary::testing;

class ProgressCliTest : public CliTest {
 protected:
  // `args` run with a terminal for stdin, stdout and stderr; what the terminal showed.
  Outcome on_terminal(const std::string& args) const {
    const std::string command = std::string(GRANARY_BINARY) + " " + args;
    const std::string shown = (dir / "terminal").string();
    const std::string cmd = "cd '" + dir.string() + "' && script -q -e -c '" + command + "' '" + shown +
                            "' < /dev/null > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "terminal"), ""};
  }
};

TEST_F(ProgressCliTest, RunShowsEveryStageOnATerminalAndNothingWhenPiped) {
  write("quick.yaml", "pipeline:\n  methods: [gicp_native]\n");
  const Outcome shown = on_terminal("run quick.yaml --out tty");
  ASSERT_EQ(shown.exit_code, 0) << shown.out;
  for (const char* line : {"3/3 sensors simulated", "2/2 registrations", "2/2 fixed-point runs", "2/2 pairs scored",
                           "3/3 maps scored"}) {
    EXPECT_NE(shown.out.find(line), std::string::npos) << line << " in:\n" << shown.out;
  }
  const Outcome quiet = on_terminal("run quick.yaml --out quiet --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("registrations"), std::string::npos) << quiet.out;
  const Outcome piped = granary("run quick.yaml --out piped");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "");
}

}  // namespace
