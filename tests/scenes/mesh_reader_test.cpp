#include "granary/scenes/mesh_file.hpp"

#include <gtest/gtest.h>

#include "mesh_file_fixture.hpp"

namespace granary::scenes {
namespace {

using MeshReaderTest = testing::MeshFileTest;

TEST_F(MeshReaderTest, StlAndOffAreRead) {
  const std::string off = write("tri.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  const LoadedMesh o = load_mesh_file(file(off));
  EXPECT_EQ(o.scene.num_faces(), 2u);
  EXPECT_EQ(o.diagnostics.open_edges, 4u);  // a square of two triangles: its rim
  const std::string stl = write("tri.stl",
                                "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                                "endloop\nendfacet\nendsolid t\n");
  const LoadedMesh s = load_mesh_file(file(stl));
  EXPECT_EQ(s.scene.num_faces(), 1u);
  EXPECT_EQ(s.diagnostics.open_edges, 3u);
  EXPECT_EQ(s.scene.truth(0).semantic, SemanticClass::kUnknown);  // no labels: unknown
}

TEST_F(MeshReaderTest, UnitsAndYUpAreApplied) {
  const std::string off = write("up.off", "OFF\n3 1 0\n0 0 0\n1000 0 0\n0 2000 0\n3 0 1 2\n");
  MeshFileOptions o = file(off);
  o.unit_scale_m = 0.001;
  o.up_axis = UpAxis::kY;
  const Eigen::AlignedBox3d box = load_mesh_file(o).scene.bounds();
  EXPECT_NEAR(box.max().x(), 1.0, 1e-12);
  EXPECT_NEAR(box.max().z(), 2.0, 1e-12);  // file +y is up
  EXPECT_NEAR(box.min().y(), 0.0, 1e-12);
}

TEST_F(MeshReaderTest, EmptyMalformedAndMissingFilesNameTheFile) {
  const std::string empty = write("empty.obj", "");
  EXPECT_EQ(error_of(empty), empty + ": the mesh file is empty");
  const std::string no_faces = write("verts.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_EQ(error_of(no_faces), no_faces + ": expected faces ('f' lines); the file has none");
  const std::string garbage = write("junk.ply", "this is not a ply file\n");
  EXPECT_EQ(error_of(garbage), garbage + ": line 1: expected a PLY file (first line 'ply')");
  const std::string all_nan = write("nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(error_of(all_nan).rfind(all_nan + ": no usable faces", 0), 0u) << error_of(all_nan);
  EXPECT_EQ(error_of((dir / "none.stl").string()), (dir / "none.stl").string() + ": cannot open the mesh file");
  EXPECT_NE(error_of((dir / "x.dae").string()).find("expected a mesh file ending in .obj, .ply, .stl or .off"),
            std::string::npos);
}

// Found by fuzz_mesh_off (tests/fuzz/regressions/): OpenMesh reserves what the counts declare.
TEST_F(MeshReaderTest, AnOffHeaderIsCheckedBeforeOpenMeshReadsIt) {
  const std::string garbage = write("garbage.off", "OFF\xcf\xdf 2 3\n");
  EXPECT_EQ(error_of(garbage).rfind(garbage + ": line 1: expected an OFF header", 0), 0u) << error_of(garbage);
  const std::string huge = write("huge.off", "OFF\n1000000000 1 0\n");
  EXPECT_EQ(error_of(huge), huge + ": vertices: expected at most 50000000, got 1000000000");
  const std::string short_file = write("short.off", "OFF\n1000 1 0\n0 0 0\n");
  EXPECT_EQ(error_of(short_file).rfind(short_file + ": declares 1000 vertices and 1 faces", 0), 0u);
  const std::string words = write("words.off", "OFF\n# counts\nfour 1 0\n");
  EXPECT_EQ(error_of(words), words + ": line 3: expected the counts 'VERTICES FACES EDGES', got 'four'");
}

TEST_F(MeshReaderTest, APlyHeaderIsCheckedBeforeOpenMeshReadsIt) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n";
  const std::string no_end = write("no_end.ply", head + "property float z\nelement face 1\n");
  EXPECT_EQ(error_of(no_end), no_end + ": expected a PLY header ending with end_header");
  const std::string huge = write("huge.ply",
                                 "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
                                 "property float y\nproperty float z\nend_header\n");
  EXPECT_EQ(error_of(huge), huge + ": element vertex: expected at most 50000000, got 1000000000");
  const std::string ok = write("tri.ply", head +
                                              "property float z\nelement face 1\nproperty list uchar int "
                                              "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(load_mesh_file(file(ok)).scene.num_faces(), 1u);
}

// Found by fuzz_mesh_ply (tests/fuzz/regressions/): OpenMesh sets the colour of a face it could
// not add, at index -1, unless granary's importer skips it.
TEST_F(MeshReaderTest, AColouredFaceOpenMeshCannotAddIsSkipped) {
  const std::string twice = write("twice.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 3\nproperty list uchar int vertex_indices\n"
                                  "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
                                  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 150 160 175\n3 0 1 2 150 160 175\n"
                                  "3 0 3 1 150 160 175\n");
  const LoadedMesh m = load_mesh_file(file(twice));
  EXPECT_EQ(m.scene.num_faces(), 2u);  // the repeated face is a complex edge to OpenMesh: dropped
  EXPECT_EQ(m.scene.truth(0).semantic, SemanticClass::kWall);  // 150 160 175 is the wall's colour
}

}  // namespace
}  // namespace granary::scenes
