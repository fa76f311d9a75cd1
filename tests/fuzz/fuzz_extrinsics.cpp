// libFuzzer target for the extrinsics reader (`register --init`), then the URDF and tf2 writers
// on what it accepted.
#include "fuzz_input.hpp"
#include "granary/core/extrinsics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  granary::fuzz::read_or_refuse([&] {
    const granary::core::Extrinsics x = granary::core::parse_extrinsics_yaml(text, "extrinsics.yaml");
    granary::core::urdf_robot(x);
    granary::core::static_transform_commands(x);
  });
  return 0;
}
