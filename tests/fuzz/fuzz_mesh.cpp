// libFuzzer target for a user's mesh file in one format (GRANARY_FUZZ_EXTENSION: .ply, .obj,
// .stl or .off), read and repaired as `scene info` and an experiment's `scene.mesh` read it.
#include <OpenMesh/Core/System/omstream.hh>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // OpenMesh's complaints about a malformed file are expected here and would only slow each run.
  omerr().disable();
  omlog().disable();
  omout().disable();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  granary::scenes::MeshFileOptions options;
  options.path = granary::fuzz::write_fuzz_file(data, size, std::string("mesh") + GRANARY_FUZZ_EXTENSION);
  granary::fuzz::read_or_refuse([&] { granary::scenes::load_mesh_file(options); });
  return 0;
}
