#include "seed_option.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace granary::apps {

void add_seed_option(CLI::App* cmd, std::optional<std::uint64_t>& seed) {
  const CLI::Validator digits(
      [](const std::string& text) {
        const bool ok = !text.empty() && text.size() <= 19 &&
                        std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
        return ok ? std::string() : "expected a non-negative integer, got '" + text + "'";
      },
      "SEED");
  cmd->add_option("--seed", seed, "override the experiment's seed")->check(digits);
}

}  // namespace granary::apps
