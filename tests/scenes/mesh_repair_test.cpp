#include "granary/scenes/mesh_file.hpp"

#include <gtest/gtest.h>

#include "mesh_file_fixture.hpp"

namespace granary::scenes {
namespace {

using MeshRepairTest = testing::MeshFileTest;

TEST_F(MeshRepairTest, NanVerticesAndDegenerateFacesAreRemovedWithWarnings) {
  const std::string path = write("bad.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 2 0 0\nv 3 0 0\n"
                                 "f 1 2 3\nf 1 2 4\nf 1 5 6\nf 1 2 3\n");
  const LoadedMesh loaded = load_mesh_file(file(path));
  EXPECT_EQ(loaded.scene.num_faces(), 1u);
  EXPECT_EQ(loaded.diagnostics.nan_vertices, 1u);
  EXPECT_EQ(loaded.diagnostics.degenerate_faces, 1u);
  EXPECT_EQ(loaded.diagnostics.duplicate_faces, 1u);
  ASSERT_EQ(loaded.warnings.size(), 3u);
  for (const auto& w : loaded.warnings) EXPECT_EQ(w.rfind(path + ": ", 0), 0u) << w;
}

// Found by fuzz_mesh_off (tests/fuzz/regressions/): the NaN scan read the counts with stoll.
TEST_F(MeshRepairTest, ACountThatIsNotANumberIsASceneFileErrorNotAnInternalOne) {
  const std::string path = write("bad_count.off", "OFF\nfour 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(error_of(path).rfind(path + ": ", 0), 0u) << error_of(path);
}

TEST_F(MeshRepairTest, APlaneIdOnFacesOffOnePlaneIsDroppedWithAWarning) {
  const std::string bent = write("bent.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 1\n3 0 1 2\n3 0 2 3\n");
  MeshFileOptions b = file(bent);
  b.labels_path = write("bent.labels", "wall 0 7\nwall 0 7\n");
  const LoadedMesh lb = load_mesh_file(b);
  EXPECT_EQ(lb.scene.truth(0).plane_id, kNoPlane);
  EXPECT_EQ(lb.diagnostics.dropped_planes, 1u);
  EXPECT_EQ(lb.warnings.size(), 1u);
}

TEST_F(MeshRepairTest, CheckSceneFindsNoFaultsInAGeneratedHall) {
  const MeshDiagnostics d = check_scene(make_warehouse(testing::small_hall()));
  EXPECT_EQ(d.nan_faces, 0u);
  EXPECT_EQ(d.degenerate_faces, 0u);
  EXPECT_EQ(d.duplicate_faces, 0u);
}

}  // namespace
}  // namespace granary::scenes
