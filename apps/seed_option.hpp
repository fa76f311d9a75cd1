// The --seed option of run and simulate: a non-negative integer. CLI11 alone would read "-5"
// into an unsigned seed as 2^64 - 5.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>

namespace granary::apps {

void add_seed_option(CLI::App* cmd, std::optional<std::uint64_t>& seed);

}  // namespace granary::apps
