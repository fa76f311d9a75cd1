// What a piece of input handling says when it rejects its input: the what() of the
// core::ConfigError it throws, or "" when it accepts the input.
#pragma once

#include <string>

#include "granary/core/config_error.hpp"

namespace granary::testing {

template <class Read>
std::string config_error_of(Read&& read) {
  try {
    read();
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace granary::testing
