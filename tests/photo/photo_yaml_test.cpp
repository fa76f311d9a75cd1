#include "granary/photo/photo_yaml.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../temp_path.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/extrinsics.hpp"

namespace granary::photo {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    photo_experiment_from_yaml(yaml, "p.yaml");
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PhotoYaml, ThePresetAndItsFieldsAreRead) {
  const PhotoExperiment e = photo_experiment_from_yaml(
      "preset: uav\nseed: 5\ntie_points: {count: 50, pixel_noise_px: 0.2}\nfine: {max_rounds: 3}\n", "p.yaml");
  EXPECT_EQ(e.network.preset, NetworkPreset::kUav);
  EXPECT_EQ(e.network.image_count, 37);
  EXPECT_EQ(e.network.seed, 5u);
  EXPECT_EQ(e.network.tie_point_count, 50);
  EXPECT_DOUBLE_EQ(e.fine.pixel_sigma_px, 0.2);  // the fine weights follow the network's noise
  EXPECT_EQ(e.fine.max_rounds, 3);
}

TEST(PhotoYaml, InvalidInputNamesFileLineAndField) {
  EXPECT_EQ(error_of("preset: drone\n"), "p.yaml:1: preset: expected close-range or uav, got 'drone'");
  EXPECT_NE(error_of("tie_points:\n  gross_fraction: 0.7\n").find("p.yaml:2: tie_points.gross_fraction"),
            std::string::npos);
  EXPECT_NE(error_of("network: {image_cnt: 3}\n").find("network.image_cnt"), std::string::npos);
}

TEST(PhotoYaml, ASceneFileIsReadFromThePhotoFilesDirectory) {
  const std::string file = "/data/hall/p.yaml";
  EXPECT_EQ(photo_experiment_from_yaml("scene: hall.yaml\n", file).scene, "/data/hall/hall.yaml");
  EXPECT_EQ(photo_experiment_from_yaml("scene: meshes/hall.obj\n", file).scene, "/data/hall/meshes/hall.obj");
  EXPECT_EQ(photo_experiment_from_yaml("scene: /abs/hall.ply\n", file).scene, "/abs/hall.ply");
  EXPECT_EQ(photo_experiment_from_yaml("scene: silo\n", file).scene, "silo");  // a preset's name
  EXPECT_EQ(photo_experiment_from_yaml("scene: hall.yaml\n", "p.yaml").scene, "hall.yaml");  // beside, in the cwd
}

TEST(PhotoYaml, TheRigReferenceIsReadWithItsStationsAndExtrinsics) {
  const std::filesystem::path dir = testing::unique_temp_path("photo_rig");
  std::filesystem::create_directories(dir);
  core::Extrinsics x;
  for (const auto& mount : sim::default_rig().sensors) x.sensors.push_back({mount.name, mount.T_base_sensor});
  x.sensors[1].T_base_sensor.translation().z() += 0.05;
  core::write_extrinsics_yaml((dir / "est.yaml").string(), x, "test");
  const std::string file = (dir / "p.yaml").string();
  const PhotoExperiment e = photo_experiment_from_yaml(
      "reference: {source: rig, extrinsics: est.yaml, stations: [[1, 2, 0, 90], [3, 4, 0.5, -45]]}\n", file);
  EXPECT_EQ(e.reference, ReferenceSource::kRig);
  ASSERT_EQ(e.rig_reference.T_world_base.size(), 2u);
  EXPECT_TRUE(e.rig_reference.T_world_base[1].translation().isApprox(Eigen::Vector3d(3, 4, 0.5)));
  EXPECT_NEAR(e.rig_reference.T_world_base[0].linear()(1, 0), 1.0, 1e-12);  // x turned to +y
  EXPECT_EQ(e.rig_reference.extrinsics_source, (dir / "est.yaml").string());  // beside the experiment
  ASSERT_EQ(e.rig_reference.merged_with.sensors.size(), 3u);
  EXPECT_DOUBLE_EQ(e.rig_reference.merged_with.find(x.sensors[1].sensor)->T_base_sensor.translation().z(),
                   x.sensors[1].T_base_sensor.translation().z());
  // The plane fits follow the rig's noise (2 cm, the Livox), not the survey scanner's.
  EXPECT_DOUBLE_EQ(e.fine.plane_fit.max_rms_m, 2.0 * 0.02 + 2e-4);

  x.sensors.pop_back();
  core::write_extrinsics_yaml((dir / "two.yaml").string(), x, "test");
  EXPECT_EQ(error_of("reference: {source: rig, extrinsics: " + (dir / "two.yaml").string() + "}\n"),
            (dir / "two.yaml").string() +
                ": sensors.rear: expected an extrinsic for every sensor of the rig (top, front, rear)");
  std::filesystem::remove_all(dir);
}

TEST(PhotoYaml, TheRigOfAnExperimentFileReplacesTheDefaultOne) {
  sim::Rig two;
  two.sensors = {sim::default_rig().sensors[0], sim::default_rig().sensors[2]};  // two 16-beam LiDARs
  two.sensors[0].name = "a";
  two.sensors[1].name = "b";
  std::string asked;
  const RigLoader load = [&](const std::string& path) {
    asked = path;
    return two;
  };
  const PhotoExperiment e = photo_experiment_from_yaml("reference: {source: rig, rig: lidar.yaml}\n", "/d/p.yaml", load);
  EXPECT_EQ(asked, "/d/lidar.yaml");  // beside the photo file
  EXPECT_EQ(e.rig_reference.rig_source, "/d/lidar.yaml");
  ASSERT_EQ(e.rig_reference.rig.sensors.size(), 2u);
  EXPECT_EQ(e.rig_reference.rig.sensors[1].name, "b");
  // The plane fits follow this rig's noise, not the default rig's Livox.
  EXPECT_DOUBLE_EQ(e.fine.plane_fit.max_rms_m, 2.0 * rig_range_sigma_m(two, e.network.distance_max_m) + 2e-4);
  EXPECT_NE(e.fine.plane_fit.max_rms_m, photo_experiment_from_yaml("reference: {source: rig}\n", "p.yaml").fine.plane_fit.max_rms_m);

  // Without a reader of experiment files, or for the scanner, a rig file is refused.
  EXPECT_EQ(error_of("reference: {source: rig, rig: lidar.yaml}\n"),
            "p.yaml:1: reference.rig: expected no rig file here: this reader takes the default rig only");
  EXPECT_EQ(error_of("reference: {rig: lidar.yaml}\n"), "p.yaml:1: reference.rig: is the rig's: set source: rig");
}

TEST(PhotoYaml, AReferenceFieldOfTheOtherSourceIsRefused) {
  EXPECT_EQ(error_of("reference: {source: lidar}\n"),
            "p.yaml:1: reference.source: expected scanner or rig, got 'lidar'");
  EXPECT_EQ(error_of("reference: {source: rig, range_noise_m: 0.01}\n"),
            "p.yaml:1: reference.range_noise_m: is the scanner's: the rig's sensors carry their own noise");
  EXPECT_EQ(error_of("reference: {extrinsics: est.yaml}\n"),
            "p.yaml:1: reference.extrinsics: is the rig's: set source: rig");
  EXPECT_NE(error_of("reference: {source: rig, stations: [[1, 2, 0]]}\n").find("reference.stations[0]: expected [x, y, z, yaw_deg]"),
            std::string::npos);
  EXPECT_NE(error_of("reference: {source: rig, stations: []}\n").find("reference.stations: expected a list of 1 to 100"),
            std::string::npos);
  EXPECT_NE(error_of("reference: {source: rig, extrinsics: /nonexistent/est.yaml}\n").find("/nonexistent/est.yaml"),
            std::string::npos);
}

}  // namespace
}  // namespace granary::photo
