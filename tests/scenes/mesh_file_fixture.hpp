// A scratch folder for the mesh-file tests, with helpers to write a file into it and to read the
// message a mesh file is rejected with; and the small hall they write and read back.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../temp_path.hpp"
#include "granary/scenes/mesh_file.hpp"
#include "granary/scenes/warehouse.hpp"

namespace granary::scenes::testing {

class MeshFileTest : public ::testing::Test {
 protected:
  std::filesystem::path dir;
  void SetUp() override {
    dir = granary::testing::unique_temp_path("granary_mesh");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  static MeshFileOptions file(const std::string& path) {
    MeshFileOptions o;
    o.path = path;
    return o;
  }
  std::string error_of(const std::string& path) const { return error_of(file(path)); }
  std::string error_of(const MeshFileOptions& o) const {
    try {
      load_mesh_file(o);
    } catch (const SceneFileError& e) {
      return e.what();
    }
    return "";
  }
};

inline WarehouseParams small_hall() {
  WarehouseParams p;
  p.length_m = 20;
  p.width_m = 10;
  p.boxes = {{{3.0, 1.0, 0.0}, {1.0, 1.0, 1.0}}};
  p.ducts = {{{-5.0, 2.0}, {5.0, 2.0}, 0.3}};
  p.truss_spacing_m = 5.0;
  p.openings = {{WallSide::kSouth, OpeningKind::kDoor, 0.0, 0.0, 3.0, 3.0}};
  return p;
}

}  // namespace granary::scenes::testing
