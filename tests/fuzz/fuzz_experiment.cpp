// libFuzzer target for the experiment parser (`granary run EXPERIMENT`), with every field
// validated as a run validates it before any work starts.
#include "fuzz_input.hpp"
#include "granary/experiment/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Relative paths in the experiment (a mesh, a LiDAR model) resolve in an empty directory.
  const std::string source = (granary::fuzz::fuzz_directory() / "experiment.yaml").string();
  granary::fuzz::read_or_refuse([&] { granary::experiment::parse_experiment(text, source); });
  return 0;
}
