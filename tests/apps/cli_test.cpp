// The command line as a user meets it: exit codes, one-line errors, nothing written on bad input.
#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

#include "../urdf_tree.hpp"
#include "cli_fixture.hpp"

namespace {

using namespace granary::testing;

TEST_F(CliTest, MissingExperimentFileIsOneLineAndExitTwo) {
  const Outcome r = granary("run " + (dir / "nope.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nope.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliTest, MalformedFieldIsOneLineNamingFileAndField) {
  write("bad.yaml", "name: bad\npipeline:\n  voxel_leaf_m: big\n");
  const Outcome r = granary("run " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:3: pipeline.voxel_leaf_m"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliTest, BrokenYamlIsOneLine) {
  write("broken.yaml", "sensors: [\n");
  const Outcome r = granary("run " + (dir / "broken.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliTest, UnknownOptionIsExitTwo) {
  EXPECT_EQ(granary("run --bogus").exit_code, 2);
  EXPECT_EQ(granary("").exit_code, 2);  // a subcommand is required
}

TEST_F(CliTest, ACropThatLeavesNothingIsExitTwoNamingThePair) {
  write("crop.yaml",
        "pipeline:\n  crop_boxes:\n    front: {min_m: [4, -20, -1], max_m: [20, 20, 5]}\n"
        "    rear: {min_m: [100, 100, 100], max_m: [101, 101, 101]}\n");
  const Outcome r = granary("run " + (dir / "crop.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pair rear -> top"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliTest, RunWritesTheReportTheCloudsAndTheExtrinsics) {
  write("quick.yaml", "seed: 3\npipeline:\n  methods: [icp, gicp]\n");
  const Outcome r = granary("run " + (dir / "quick.yaml").string() + " --out " + (dir / "out").string() + " --seed 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("GICP"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sparse-dense: front -> top"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sparse-sparse: rear -> top"), std::string::npos) << r.out;
  for (const char* f :
       {"report.json", "report.md", "top_view_before.png", "top_view_after.png", "extrinsics_gt.yaml",
        "extrinsics_init.yaml", "extrinsics_est.yaml", "clouds/top.pcd", "clouds/front.pcd", "clouds/rear.pcd"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  }
  const auto report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
  EXPECT_EQ(report["seed"], 4);  // --seed overrides the file
  EXPECT_EQ(report["results"].size(), 4u);
  EXPECT_EQ(report["primary_method"], "icp");  // methods listed without primary_method: the first
  std::string root;
  EXPECT_EQ(urdf_tree_problem(slurp(dir / "out" / "extrinsics_est.urdf"), &root), "");
  EXPECT_EQ(root, "base_link");
}

// PCL's methods give the same numbers on any thread count, the native engine's within 1e-9.
TEST_F(CliTest, RunResultsDoNotDependOnTheThreadCount) {
  write("threads.yaml", "pipeline:\n  methods: [gicp, gicp_native, p2plane_native]\n");
  std::vector<nlohmann::json> results;
  for (const char* threads : {"1", "2"}) {
    const fs::path out = dir / (std::string("out") + threads);
    const Outcome r =
        granary("run " + (dir / "threads.yaml").string() + " --out " + out.string() + " --threads " + threads);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    results.push_back(nlohmann::json::parse(slurp(out / "report.json"))["results"]);
  }
  ASSERT_EQ(results[0].size(), 6u);
  ASSERT_EQ(results[0].size(), results[1].size());
  for (std::size_t i = 0; i < results[0].size(); ++i) {
    const auto& one = results[0][i];
    const auto& two = results[1][i];
    const double tolerance = one["method"] == "gicp" ? 0.0 : 1e-9;
    for (const char* field : {"rotation_error_deg", "translation_error_m", "point_to_plane_error_m"}) {
      EXPECT_LE(std::abs(one[field].get<double>() - two[field].get<double>()), tolerance)
          << one["method"] << " " << one["sensor"] << " " << field;
    }
  }
}

TEST_F(CliTest, NegativeThreadsIsOneLineAndExitTwo) {
  const Outcome r = granary("run --threads -1 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliTest, SimulateWritesCloudsAndBothExtrinsics) {
  const Outcome r = granary("simulate " + std::string(GRANARY_SOURCE_DIR) + "/experiments/default.yaml --out " +
                            (dir / "sim").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"extrinsics_gt.yaml", "extrinsics_init.yaml", "clouds/top.pcd", "clouds/front.pcd", "clouds/rear.pcd"}) {
    EXPECT_TRUE(fs::exists(dir / "sim" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "sim" / "report.json"));  // no registration
  const std::string pcd = slurp(dir / "sim" / "clouds" / "front.pcd");
  EXPECT_NE(pcd.find("FIELDS x y z intensity ring time label plane_id"), std::string::npos);
  EXPECT_NE(pcd.find("DATA binary"), std::string::npos);
  EXPECT_NE(slurp(dir / "sim" / "extrinsics_gt.yaml").find("front"), std::string::npos);
}

TEST_F(CliTest, SimulateTakesAModelFileAndPhysicsOverrides) {
  write("four.yaml", "pattern: spinning\nelevations_deg: [-10, -5, 0, 5]\ncolumns: 900\n");
  write("exp.yaml",
        "sensors:\n"
        "  - {name: top, model: vlp16, xyz_m: [0, 0, 1.9], physics: {dust_rate_per_m: 0.01, max_returns: 1}}\n"
        "  - {name: low, model: four.yaml, xyz_m: [0.5, 0, 1.0], physics: {dropout: false}}\n"
        "pipeline: {reference: top}\n");
  const Outcome r = granary("simulate " + (dir / "exp.yaml").string() + " --out " + (dir / "sim").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("low: 3600 points"), std::string::npos) << r.out;  // 4 x 900, every beam on the hall
  EXPECT_TRUE(fs::exists(dir / "sim" / "clouds" / "low.pcd"));
}

TEST_F(CliTest, SimulateWithAnUnknownModelIsOneLineAndExitTwo) {
  write("exp.yaml", "sensors:\n  - {name: a, model: vlp17}\n  - {name: b, model: vlp16}\npipeline: {reference: b}\n");
  const Outcome r = granary("simulate " + (dir / "exp.yaml").string() + " --out " + (dir / "sim").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("exp.yaml:2: sensors[0].model: expected one of vlp16"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sim"));
  write("bad.yaml",
        "sensors:\n  - {name: a, model: vlp16, physics: {return_rule: loudest}}\n"
        "  - {name: b, model: vlp16}\npipeline: {reference: b}\n");
  const Outcome bad = granary("simulate " + (dir / "bad.yaml").string() + " --out " + (dir / "sim").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("sensors[0].physics.return_rule"), std::string::npos) << bad.err;
}

TEST_F(CliTest, EvaluateScoresTheCloudsOfARunLikeTheRunDid) {
  write("quick.yaml", "pipeline:\n  methods: [gicp]\n");
  const fs::path run = dir / "run";
  ASSERT_EQ(granary("run " + (dir / "quick.yaml").string() + " --out " + run.string()).exit_code, 0);
  const Outcome r = granary("evaluate --cloud top=" + (run / "clouds/top.pcd").string() +
                            " --cloud front=" + (run / "clouds/front.pcd").string() +
                            " --cloud rear=" + (run / "clouds/rear.pcd").string() + " --extrinsics " +
                            (run / "extrinsics_est.yaml").string() + " --truth " +
                            (run / "extrinsics_gt.yaml").string() + " --out " + (dir / "eval").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"report.json", "report.md", "top_view.png"}) EXPECT_TRUE(fs::exists(dir / "eval" / f)) << f;
  const auto evaluated = nlohmann::json::parse(slurp(dir / "eval" / "report.json"));
  const auto ran = nlohmann::json::parse(slurp(run / "report.json"));
  ASSERT_EQ(evaluated["results"].size(), 2u);
  for (const auto& e : evaluated["results"]) {
    for (const auto& g : ran["results"]) {
      if (g["sensor"] != e["sensor"]) continue;
      // The same estimate against the same truth: the same pose error, through the YAML files.
      EXPECT_NEAR(e["rotation_error_deg"].get<double>(), g["rotation_error_deg"].get<double>(), 1e-6) << e["sensor"];
      EXPECT_NEAR(e["translation_error_m"].get<double>(), g["translation_error_m"].get<double>(), 1e-7) << e["sensor"];
    }
    EXPECT_LT(e["point_to_plane_error_m"].get<double>(), 0.1) << e["sensor"];
    EXPECT_NEAR(e["point_to_plane_error_m"].get<double>(),
                0.5 * (e["point_to_plane_source_to_target_m"].get<double>() +
                       e["point_to_plane_target_to_source_m"].get<double>()),
                1e-12)
        << e["sensor"];
  }
  ASSERT_EQ(evaluated["map_quality"]["maps"].size(), 2u);
  EXPECT_FALSE(evaluated["planar_consistency"][0]["ransac_planes"].empty());
}

TEST_F(CliTest, EvaluateRejectsACloudWithoutAnExtrinsic) {
  write("ext.yaml", "base_frame: base_link\nsensors:\n  top: {xyz_m: [0, 0, 1], quaternion_xyzw: [0, 0, 0, 1]}\n");
  write("a.pcd",
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
  const Outcome r =
      granary("evaluate --cloud top=" + (dir / "a.pcd").string() + " --cloud side=" + (dir / "a.pcd").string() +
              " --extrinsics " + (dir / "ext.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("ext.yaml: sensors.side: expected an entry for cloud 'side'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Outcome missing = granary("evaluate --cloud top=" + (dir / "none.pcd").string() + " --extrinsics " +
                                  (dir / "ext.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("none.pcd"), std::string::npos) << missing.err;
}

}  // namespace
