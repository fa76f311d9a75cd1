// Internal: the star's prepared pair a registration ran on, for the scorers of simulated runs
// and of real clouds alike.
#pragma once

#include <stdexcept>
#include <string>

#include "granary/registration/pipeline.hpp"

namespace granary::experiment::detail {

inline const registration::PreparedPair& prepared_pair(const registration::StarResult& star,
                                                       const registration::PairRegistration& reg) {
  for (const auto& p : star.pairs) {
    if (p.source == reg.source && p.target == reg.target) return p;
  }
  throw std::logic_error("no prepared pair " + reg.source + " -> " + reg.target);
}

}  // namespace granary::experiment::detail
