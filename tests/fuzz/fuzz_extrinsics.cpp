// libFuzzer target for the extrinsics reader (`register --init`), then the URDF and tf2 writers
// on what it accepted.
#include "fuzz_input.hpp"
#include "granary/experiment/extrinsics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  granary::fuzz::read_or_refuse([&] {
    const granary::experiment::Extrinsics x = granary::experiment::parse_extrinsics_yaml(text, "extrinsics.yaml");
    granary::experiment::urdf_robot(x);
    granary::experiment::static_transform_commands(x);
  });
  return 0;
}
