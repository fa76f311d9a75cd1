#include "granary/core/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace granary::core {

std::string fixed_text(double v, int precision) {
  if (!std::isfinite(v)) return "n/a";
  const int size = std::snprintf(nullptr, 0, "%.*f", precision, v);
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), "%.*f", precision, v);
  text.resize(static_cast<std::size_t>(size));
  return text;
}

}  // namespace granary::core
