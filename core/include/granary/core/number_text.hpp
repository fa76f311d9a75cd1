// Numbers as the reports and summaries print them.
#pragma once

#include <string>

namespace granary::core {

// `v` with `precision` digits after the point ("%.*f"), whole however large; "n/a" when it is
// not finite (an undefined metric, never a number that looks measured).
std::string fixed_text(double v, int precision);

}  // namespace granary::core
