#include "granary/scenes/mesh_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <vector>

#include "mesh_file_fixture.hpp"
#include "scene_checks.hpp"

namespace granary::scenes {
namespace {

namespace fs = std::filesystem;
using MeshWriterTest = testing::MeshFileTest;
using testing::small_hall;

// Same triangles (as sets of positions) with the same labels, in any order.
void expect_same_faces_and_labels(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.num_faces(), b.num_faces());
  auto keyed = [](const Scene& s) {
    std::map<std::vector<long long>, FaceTruth> out;
    for (const auto& f : s.mesh().faces()) {
      std::vector<long long> key;
      auto v = testing::face_points(s.mesh(), f);
      std::sort(v.begin(), v.end(), [](const auto& p, const auto& q) {
        return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
      });
      for (const auto& p : v) {
        for (int k = 0; k < 3; ++k) key.push_back(std::llround(p[k] * 1e5));
      }
      out[key] = s.truth(f.idx());
    }
    return out;
  };
  const auto ka = keyed(a);
  const auto kb = keyed(b);
  ASSERT_EQ(ka.size(), kb.size());
  for (const auto& [key, t] : ka) {
    ASSERT_TRUE(kb.count(key));
    const FaceTruth u = kb.at(key);
    EXPECT_EQ(u.semantic, t.semantic);
    EXPECT_EQ(u.instance, t.instance);
    EXPECT_EQ(u.plane_id == kNoPlane, t.plane_id == kNoPlane);
    if (t.plane_id != kNoPlane) {
      EXPECT_TRUE(b.planes()[u.plane_id].normal.isApprox(a.planes()[t.plane_id].normal, 1e-6))
          << b.planes()[u.plane_id].normal.transpose() << " vs " << a.planes()[t.plane_id].normal.transpose() << " "
          << t.plane_id << " " << u.plane_id << " " << to_string(t.semantic);
    }
  }
}

TEST_F(MeshWriterTest, PlyRoundTripKeepsFacesAndLabelsInItsFaceProperties) {
  const Scene scene = make_warehouse(small_hall());
  const std::string path = (dir / "hall.ply").string();
  write_scene_mesh(scene, path);
  const LoadedMesh loaded = load_mesh_file(file(path));
  EXPECT_EQ(loaded.diagnostics.label_source, "face properties");
  EXPECT_TRUE(loaded.warnings.empty());
  expect_same_faces_and_labels(scene, loaded.scene);
  testing::expect_truth_is_consistent(loaded.scene);
}

TEST_F(MeshWriterTest, ObjRoundTripKeepsFacesAndLabelsThroughTheLabelFile) {
  const Scene scene = make_warehouse(small_hall());
  const std::string path = (dir / "hall.obj").string();
  const auto written = write_scene_mesh(scene, path);
  EXPECT_TRUE(fs::exists(path + ".labels"));
  MeshFileOptions o = file(path);
  o.labels_path = path + ".labels";
  const LoadedMesh loaded = load_mesh_file(o);
  EXPECT_EQ(loaded.diagnostics.label_source, "label file");
  expect_same_faces_and_labels(scene, loaded.scene);
  testing::expect_truth_is_consistent(loaded.scene);
}

TEST_F(MeshWriterTest, ObjWithoutLabelsTakesClassesFromFaceColours) {
  const Scene scene = make_warehouse(small_hall());
  const std::string path = (dir / "hall.obj").string();
  write_scene_mesh(scene, path);
  const LoadedMesh loaded = load_mesh_file(file(path));
  ASSERT_EQ(loaded.scene.num_faces(), scene.num_faces());
  EXPECT_EQ(loaded.diagnostics.label_source, "face colours");
  const auto a = area_per_class(scene);
  const auto b = area_per_class(loaded.scene);
  for (const auto& [c, area] : a) EXPECT_NEAR(b.at(c), area, 1e-6 * area) << to_string(c);
}

}  // namespace
}  // namespace granary::scenes
