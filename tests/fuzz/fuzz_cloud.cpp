// libFuzzer target for a user's cloud file (PCD or PLY, GRANARY_FUZZ_EXTENSION): the header
// checks of core/cloud_header_check and the loader behind them, as `register` and `evaluate`
// read a cloud.
#include <pcl/console/print.h>

#include "fuzz_input.hpp"
#include "granary/core/cloud_file.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // PCL's warnings about a malformed file are expected here and would only slow each run.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = granary::fuzz::write_fuzz_file(data, size, std::string("cloud") + GRANARY_FUZZ_EXTENSION);
  granary::fuzz::read_or_refuse([&] { granary::core::load_cloud(path); });
  return 0;
}
