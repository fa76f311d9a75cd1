// libFuzzer target for the sweep parser (`granary sweep SPEC`): the spec and, through it, the
// experiment of every trial, as a sweep validates them before any trial runs.
#include "fuzz_input.hpp"
#include "granary/studies/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string dir = granary::fuzz::fuzz_directory().string();
  granary::fuzz::read_or_refuse([&] { granary::studies::parse_sweep_spec(text, dir + "/sweep.yaml", dir); });
  return 0;
}
