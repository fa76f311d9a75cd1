// granary check: a regression gate against a baseline; exit 1 on any regression, and on a run or
// sweep that did not complete.

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "granary/studies/regression_check.hpp"

namespace granary::apps {
namespace {

struct CheckArgs {
  std::string target;
  std::string baseline;
};

int run_check(const CheckArgs& a) {
  const auto checks = studies::load_baseline(a.baseline);
  const std::string problem = studies::unfinished_problem(a.target);
  if (!problem.empty()) {
    std::cerr << "granary: check fails: " << problem << "\n";
    return kExitFailedCheck;
  }
  const auto regressions = studies::check_against_baseline(a.target, checks);
  for (const auto& r : regressions) std::cout << "REGRESSION " << r.message << "\n";
  std::cout << "granary: " << checks.size() - regressions.size() << " of " << checks.size() << " checks pass against "
            << a.baseline << "\n";
  return regressions.empty() ? kExitOk : kExitFailedCheck;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand("check", "compare a report or a sweep with a baseline; exit 1 on any regression");
  cmd->add_option("target", a->target, "report.json, a run's directory, or a sweep directory")->required();
  cmd->add_option("--baseline", a->baseline, "baseline JSON")->required();
  return {cmd, [a] { return run_check(*a); }};
}

}  // namespace granary::apps
