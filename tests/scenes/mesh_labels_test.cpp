#include "granary/scenes/mesh_file.hpp"

#include <gtest/gtest.h>

#include "mesh_file_fixture.hpp"

namespace granary::scenes {
namespace {

using MeshLabelsTest = testing::MeshFileTest;

TEST_F(MeshLabelsTest, LabelFileNamesClassesAndItsErrorsTheLine) {
  const std::string off = write("two.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  MeshFileOptions o = file(off);
  o.labels_path = write("two.labels", "# a comment\nplane 0 0 0 1 0\ngrain 0 0\n5 3\n");
  const LoadedMesh m = load_mesh_file(o);
  EXPECT_EQ(m.scene.truth(0).semantic, SemanticClass::kGrain);
  EXPECT_EQ(m.scene.truth(0).plane_id, 0);
  EXPECT_EQ(m.scene.truth(1).semantic, SemanticClass::kEquipment);
  EXPECT_EQ(m.scene.truth(1).instance, 3);
  o.labels_path = write("bad.labels", "grain\nsilo\n");
  EXPECT_NE(error_of(o).find("bad.labels:2: expected a class name or number, got 'silo'"), std::string::npos)
      << error_of(o);
  o.labels_path = write("short.labels", "grain\n");
  EXPECT_NE(error_of(o).find("expected one label line per mesh face (2), got 1"), std::string::npos);
}

}  // namespace
}  // namespace granary::scenes
