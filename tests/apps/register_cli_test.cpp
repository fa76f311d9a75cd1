// `granary register` on clouds as a user has them: the PCD files and coarse extrinsics that a
// simulated run leaves behind stand in for a real robot's scans; truth checks the answer.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <nlohmann/json.hpp>

#include "../urdf_tree.hpp"
#include "cli_fixture.hpp"
#include "granary/core/cloud_file.hpp"
#include "granary/core/pose.hpp"
#include "granary/experiment/cloud_registration.hpp"
#include "granary/core/extrinsics.hpp"

namespace {

using namespace granary::testing;
using granary::core::Extrinsics;
using granary::core::read_extrinsics_yaml;

Eigen::Isometry3d relative(const Extrinsics& x, const std::string& target, const std::string& source) {
  return x.find(target)->T_base_sensor.inverse() * x.find(source)->T_base_sensor;
}

double rotation_deg(const Eigen::Isometry3d& E) {
  return granary::core::rad_to_deg(granary::core::rotation_angle(E.linear()));
}

class RegisterCliTest : public CliTest {
 protected:
  // A simulated robot's scans and mechanical measurement, as files.
  void simulate(int seed) {
    const Outcome r = granary("run --seed " + std::to_string(seed) + " --out " + (dir / "sim").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::string clouds() const {
    std::string args;
    for (const char* s : {"top", "front", "rear"})
      args += std::string(" --cloud ") + s + "=" + (dir / "sim" / "clouds" / s).string() + ".pcd";
    return args;
  }
};

TEST_F(RegisterCliTest, RecoversTheRigFromPcdFilesAndCoarseExtrinsics) {
  simulate(2);
  write("pipeline.yaml", "methods: [gicp]\n");  // its primary method: the only one listed
  const Outcome r = granary("register" + clouds() + " --init " + (dir / "sim" / "extrinsics_init.yaml").string() +
                            " --config " + (dir / "pipeline.yaml").string() + " --out " + (dir / "reg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reference 'top'"), std::string::npos) << r.out;
  for (const char* f : {"report.json", "report.md", "extrinsics_est.yaml", "extrinsics_est.urdf",
                        "extrinsics_est_static_tf.txt", "merged.ply", "top_view.png"}) {
    EXPECT_TRUE(fs::exists(dir / "reg" / f)) << f;
  }
  const std::string md = slurp(dir / "reg" / "report.md");
  EXPECT_EQ(md.rfind("# granary register\n", 0), 0u) << md.substr(0, 80);
  EXPECT_NE(md.find("(top_view.png)"), std::string::npos);
  EXPECT_EQ(granary::testing::urdf_tree_problem(slurp(dir / "reg" / "extrinsics_est.urdf")), "");
  const Extrinsics gt = read_extrinsics_yaml((dir / "sim" / "extrinsics_gt.yaml").string());
  const Extrinsics est = read_extrinsics_yaml((dir / "reg" / "extrinsics_est.yaml").string());
  for (const char* s : {"front", "rear"}) {
    const Eigen::Isometry3d E = relative(gt, "top", s).inverse() * relative(est, "top", s);
    EXPECT_LT(rotation_deg(E), 0.5) << s;
    EXPECT_LT(E.translation().norm(), 0.05) << s;
  }
  const auto report = nlohmann::json::parse(slurp(dir / "reg" / "report.json"));
  EXPECT_EQ(report["results"].size(), 2u);
  for (const auto& res : report["results"]) {  // scored both ways round, centimetres on a good estimate
    EXPECT_LT(res["point_to_plane_source_to_target_m"].get<double>(), 0.15) << res.dump();
    EXPECT_LT(res["point_to_plane_target_to_source_m"].get<double>(), 0.15) << res.dump();
  }
  EXPECT_EQ(report["overlaps"].size(), 3u);
  // The truth-free metrics of the estimate: map quality and planes both sensors see.
  ASSERT_TRUE(report.contains("evaluation"));
  EXPECT_FALSE(report["evaluation"]["map_quality"].empty()) << report["evaluation"].dump();
  EXPECT_FALSE(report["evaluation"]["planar_consistency"].empty()) << report["evaluation"].dump();
  EXPECT_TRUE(fs::exists(dir / "reg" / "report.md"));
  pcl::PointCloud<pcl::PointXYZRGB> merged;
  ASSERT_EQ(pcl::io::loadPLYFile((dir / "reg" / "merged.ply").string(), merged), 0);
  const auto top = granary::core::load_cloud((dir / "sim" / "clouds" / "top.pcd").string());
  EXPECT_GT(merged.size(), top->size());
}

// Scans taken while the robot moves (1 m/s forward, turning 20 deg/s): registered as given they
// are distorted; with the twist on the command line every scan is deskewed from its points' time
// field first, and the rig comes back as from a standing robot.
TEST_F(RegisterCliTest, ScansOfAMovingRobotAreDeskewedFromTheTwist) {
  write("moving.yaml",
        "seed: 4\nrobot: {velocity_mps: [1.0, 0.0, 0.0], yaw_rate_deg_s: 20.0}\n"
        "pipeline: {methods: [gicp]}\n");
  const Outcome s = granary("run " + path("moving.yaml") + " --out " + (dir / "sim").string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  write("pipeline.yaml", "methods: [gicp]\n");
  const std::string common = "register" + clouds() + " --init " + (dir / "sim" / "extrinsics_init.yaml").string() +
                             " --config " + (dir / "pipeline.yaml").string();
  const Outcome raw = granary(common + " --out " + (dir / "raw").string());
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  const Outcome fixed = granary(common + " --velocity-mps 1,0,0 --yaw-rate-deg-s 20 --out " + (dir / "fixed").string());
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  const Extrinsics gt = read_extrinsics_yaml((dir / "sim" / "extrinsics_gt.yaml").string());
  const auto error_of = [&](const std::string& run, const std::string& sensor) {
    const Extrinsics est = read_extrinsics_yaml((dir / run / "extrinsics_est.yaml").string());
    return relative(gt, "top", sensor).inverse() * relative(est, "top", sensor);
  };
  const Eigen::Isometry3d raw_front = error_of("raw", "front");
  EXPECT_TRUE(rotation_deg(raw_front) > 0.5 || raw_front.translation().norm() > 0.05)
      << rotation_deg(raw_front) << " deg, " << raw_front.translation().norm() << " m";
  for (const char* sensor : {"front", "rear"}) {
    const Eigen::Isometry3d E = error_of("fixed", sensor);
    EXPECT_LT(rotation_deg(E), 0.5) << sensor;
    EXPECT_LT(E.translation().norm(), 0.05) << sensor;
  }
  EXPECT_LT(rotation_deg(error_of("fixed", "front")), rotation_deg(raw_front));
  const auto report = nlohmann::json::parse(slurp(dir / "fixed" / "report.json"));
  EXPECT_NEAR(report["deskew"]["yaw_rate_deg_s"].get<double>(), 20.0, 1e-9);
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir / "raw" / "report.json"))["deskew"].is_null());
  // A cloud without a time field cannot be deskewed: one line, exit 2.
  pcl::PointCloud<pcl::PointXYZ> plain;
  plain.push_back({1.0f, 2.0f, 3.0f});
  pcl::io::savePCDFileBinary(path("plain.pcd"), plain);
  const Outcome no_time = granary("register --cloud a=" + path("plain.pcd") + " --cloud b=" + path("plain.pcd") +
                                  " --yaw-rate-deg-s 5 --out " + path("x"));
  EXPECT_EQ(no_time.exit_code, 2) << no_time.err;
  EXPECT_EQ(lines(no_time.err), 1) << no_time.err;
  EXPECT_NE(no_time.err.find("time field"), std::string::npos) << no_time.err;
}

TEST_F(RegisterCliTest, TwoRoughlyAlignedCloudsNeedNoInitialExtrinsics) {
  simulate(3);
  // The front scan brought into the top LiDAR's frame by the coarse extrinsics, saved as PLY:
  // the two clouds are roughly aligned, as a user's pre-aligned pair would be.
  const Extrinsics init = read_extrinsics_yaml((dir / "sim" / "extrinsics_init.yaml").string());
  const auto front = granary::core::load_cloud((dir / "sim" / "clouds" / "front.pcd").string());
  const auto front_in_top = granary::registration::transformed(*front, relative(init, "top", "front"));
  ASSERT_EQ(pcl::io::savePLYFileBinary((dir / "front_in_top.ply").string(), *front_in_top), 0);
  const Outcome r =
      granary("register --cloud top=" + (dir / "sim" / "clouds" / "top.pcd").string() +
              " --cloud front=" + (dir / "front_in_top.ply").string() + " --out " + (dir / "reg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Extrinsics est = read_extrinsics_yaml((dir / "reg" / "extrinsics_est.yaml").string());
  EXPECT_EQ(est.base_frame, "base_link");  // the ROS name when nothing names the base
  std::string root;
  EXPECT_EQ(granary::testing::urdf_tree_problem(slurp(dir / "reg" / "extrinsics_est.urdf"), &root), "");
  EXPECT_EQ(root, "base_link");
  EXPECT_EQ(slurp(dir / "reg" / "extrinsics_est_static_tf.txt").find("--frame-id top --child-frame-id top"),
            std::string::npos);
  const Extrinsics gt = read_extrinsics_yaml((dir / "sim" / "extrinsics_gt.yaml").string());
  // est's "front" is the frame of front_in_top.ply: T_top_front_est * T_front_in_top^-1 ...
  const Eigen::Isometry3d T_top_front_est = relative(est, "top", "front") * relative(init, "top", "front");
  const Eigen::Isometry3d E = relative(gt, "top", "front").inverse() * T_top_front_est;
  EXPECT_LT(rotation_deg(E), 0.5);
  EXPECT_LT(E.translation().norm(), 0.05);
}

TEST_F(RegisterCliTest, BadInputIsOneLineAndExitTwo) {
  simulate(1);
  const std::string init = " --init " + (dir / "sim" / "extrinsics_init.yaml").string();
  const std::string out = " --out " + (dir / "reg").string();
  Outcome r = granary("register --cloud top=" + (dir / "nope.pcd").string() +
                      " --cloud front=" + (dir / "sim" / "clouds" / "front.pcd").string() + init + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nope.pcd: cannot open the cloud file"), std::string::npos) << r.err;

  r = granary("register" + clouds() + " --cloud side=" + (dir / "sim" / "clouds" / "top.pcd").string() + init + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("extrinsics_init.yaml: sensors.side: expected the extrinsic of cloud 'side'"), std::string::npos)
      << r.err;

  r = granary("register" + clouds() + out);  // three clouds need coarse extrinsics
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--init"), std::string::npos) << r.err;

  r = granary("register --cloud top" + init + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected NAME=FILE"), std::string::npos) << r.err;

  write("garbage.pcd", "this is not a point cloud\n");
  r = granary("register --cloud a=" + (dir / "garbage.pcd").string() +
              " --cloud b=" + (dir / "sim" / "clouds" / "top.pcd").string() + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("garbage.pcd"), std::string::npos) << r.err;

  write("bad.yaml", "reference: nobody\n");
  r = granary("register" + clouds() + init + " --config " + (dir / "bad.yaml").string() + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml: reference: expected auto, by-density or one of the clouds (top, front"),
            std::string::npos)
      << r.err;

  // No joint from a frame to itself: a cloud named like the base frame, and a --base-frame that
  // contradicts --init.
  const std::string pair = " --cloud base_link=" + (dir / "sim" / "clouds" / "top.pcd").string() +
                           " --cloud front=" + (dir / "sim" / "clouds" / "front.pcd").string();
  r = granary("register" + pair + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--cloud: expected a sensor name other than the base frame 'base_link'"), std::string::npos)
      << r.err;
  r = granary("register" + clouds() + init + " --base-frame body" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--base-frame: expected no --base-frame, or the base frame of"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "reg"));
}

TEST_F(RegisterCliTest, BaseFrameNamesTheParentOfAPairRegisteredWithoutInit) {
  simulate(1);
  write("pipeline.yaml", "methods: [gicp]\n");
  const Outcome r = granary("register --cloud top=" + (dir / "sim" / "clouds" / "top.pcd").string() +
                            " --cloud front=" + (dir / "sim" / "clouds" / "front.pcd").string() +
                            " --base-frame body --config " + path("pipeline.yaml") + " --out " + path("reg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_extrinsics_yaml((dir / "reg" / "extrinsics_est.yaml").string()).base_frame, "body");
  std::string root;
  EXPECT_EQ(granary::testing::urdf_tree_problem(slurp(dir / "reg" / "extrinsics_est.urdf"), &root), "");
  EXPECT_EQ(root, "body");
  EXPECT_NE(slurp(dir / "reg" / "extrinsics_est_static_tf.txt").find("--frame-id body --child-frame-id top"),
            std::string::npos);
}

}  // namespace
