// The automatic overlap and the reference choice on the default rig (Wu et al. 2026's
// situation): the reference by overlap is the sparse top LiDAR, by density the dense front one;
// the rear LiDAR does not overlap the front one and is registered through the top one.
#include <gtest/gtest.h>

#include <pcl/kdtree/kdtree_flann.h>

#include "granary/core/units.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/sim/embree_scene.hpp"

namespace granary::experiment {
namespace {

using registration::Method;

ExperimentConfig auto_crop_config(const std::string& reference) {
  ExperimentConfig c = default_experiment();
  c.seed = 3;
  c.pipeline.reference = reference;
  c.pipeline.crop = registration::CropMode::kAuto;
  c.pipeline.methods = {Method::kGicp};
  c.primary_method = Method::kGicp;
  return c;
}

const ResultRow& row_of(const ExperimentOutcome& o, const std::string& sensor) {
  for (const auto& r : o.rows) {
    if (r.registration.source == sensor) return r;
  }
  throw std::runtime_error("no row for " + sensor);
}

TEST(OverlapTest, AutoChoosesTheSparseTopLidarAndRegistersEveryone) {
  const ExperimentOutcome o = run_experiment(auto_crop_config("auto"));
  EXPECT_EQ(o.star.reference.sensor, "top") << o.star.reference.reason;
  EXPECT_NE(o.star.reference.reason.find("overlaps 2 of the other 2"), std::string::npos) << o.star.reference.reason;
  ASSERT_EQ(o.star.edges.size(), 2u);
  for (const auto& e : o.star.edges) EXPECT_EQ(e.target, "top") << e.source;
  for (const std::string sensor : {"front", "rear"}) {
    const ResultRow& r = row_of(o, sensor);
    EXPECT_TRUE(r.registration.result.converged) << sensor;
    EXPECT_LT(r.error.rotation_deg(), 0.5) << sensor;
    EXPECT_LT(r.error.translation_m, 0.05) << sensor;
  }
}

// The evaluation scores the region the pipeline registered: under crop: auto the accuracy bound
// takes its samples from the points the footprint crop kept, not from the whole scan (a crop
// box, if the file had one, plays no part).
TEST(OverlapTest, TheEvaluationScoresTheRegionThePipelineCropped) {
  ExperimentConfig c = auto_crop_config("auto");
  c.pipeline.crop_boxes_base.clear();
  const ExperimentOutcome o = run_experiment(c);
  ASSERT_EQ(o.pairs.size(), o.star.pairs.size());
  for (std::size_t i = 0; i < o.pairs.size(); ++i) {
    const auto& pair = o.star.pairs[i];
    const SimulatedSensor& source = o.sensor(pair.source);
    ASSERT_EQ(pair.source_kept.size(), pair.source_cropped_base->size()) << pair.source;
    std::size_t kept_on_planes = 0;
    std::size_t all_on_planes = 0;
    for (int k : pair.source_kept) kept_on_planes += source.scan[static_cast<std::size_t>(k)].plane_id >= 0;
    for (const auto& p : source.scan) all_on_planes += p.plane_id >= 0;
    EXPECT_EQ(o.pairs[i].bound.samples, kept_on_planes) << pair.source;
    EXPECT_LT(kept_on_planes, all_on_planes) << pair.source;  // the crop did remove points
    EXPECT_GT(kept_on_planes, 0u) << pair.source;
  }
}

TEST(OverlapTest, ByDensityChoosesTheDenseLidarAndReachesTheRearThroughTheTop) {
  const ExperimentOutcome o = run_experiment(auto_crop_config("by-density"));
  EXPECT_EQ(o.star.reference.sensor, "front") << o.star.reference.reason;
  // The rear and the front LiDAR see nothing in common.
  for (const auto& ov : o.star.overlaps) {
    if ((ov.a == "front" && ov.b == "rear") || (ov.a == "rear" && ov.b == "front")) {
      EXPECT_LT(ov.ratio(), 0.01);
    }
  }
  ASSERT_EQ(o.star.edges.size(), 2u);
  EXPECT_EQ(o.star.edges[0].source, "top");
  EXPECT_EQ(o.star.edges[0].target, "front");
  EXPECT_EQ(o.star.edges[1].source, "rear");
  EXPECT_EQ(o.star.edges[1].target, "top");  // through the intermediate
  const ResultRow& rear = row_of(o, "rear");
  EXPECT_EQ(rear.registration.reference, "front");
  EXPECT_TRUE(rear.registration.result.converged);
  // Composed along two registrations, the rear's extrinsic relative to the front one.
  EXPECT_LT(rear.reference_error.rotation_deg(), 0.5);
  EXPECT_LT(rear.reference_error.translation_m, 0.05);
}

// The paper's boxes are keyed by the sensor registered to the top LiDAR; under by-density the
// top LiDAR is itself a source, and its pair with the front one is the front box's region.
TEST(OverlapTest, ByDensityWorksUnderTheCropBoxes) {
  ExperimentConfig c = default_experiment();
  c.seed = 3;
  c.pipeline.reference = "by-density";
  c.pipeline.methods = {Method::kGicpNative};
  c.primary_method = Method::kGicpNative;
  ASSERT_EQ(c.pipeline.crop, registration::CropMode::kBoxes);
  EvaluationSet pose_only;
  pose_only.point_to_plane = pose_only.accuracy_bound = pose_only.planar_consistency = false;
  pose_only.map_quality = pose_only.fixed_point = false;
  const ExperimentOutcome o = run_experiment(c, pose_only);
  ASSERT_EQ(o.star.pairs.size(), 2u);
  const registration::PreparedPair& top = o.star.pairs[0];
  ASSERT_EQ(top.source, "top");
  const registration::CropBox& box = c.pipeline.crop_boxes_base.at("front");
  for (const auto& p : *top.source_cropped_base) {
    ASSERT_TRUE((p.getVector3fMap().cast<double>().array() >= box.min_m.array() - 1e-6).all());
    ASSERT_TRUE((p.getVector3fMap().cast<double>().array() <= box.max_m.array() + 1e-6).all());
  }
  for (const std::string sensor : {"top", "rear"}) {
    const ResultRow& r = row_of(o, sensor);
    EXPECT_TRUE(r.registration.result.converged) << sensor;
    EXPECT_LT(r.reference_error.rotation_deg(), 0.5) << sensor;
    EXPECT_LT(r.reference_error.translation_m, 0.05) << sensor;
  }
}

TEST(OverlapTest, TheRearCannotBeRegisteredDirectlyAgainstTheDenseLidar) {
  const ExperimentOutcome o = run_experiment(auto_crop_config("auto"));
  std::vector<registration::SensorCloud> clouds;
  for (const auto& s : o.sensors) {
    auto cloud = pcl::make_shared<registration::Cloud>();
    for (const auto& p : s.scan) cloud->push_back(registration::Point(p.x, p.y, p.z));
    clouds.push_back({s.mount.name, cloud, s.T_base_sensor_init});
  }
  const auto& settings = o.config.pipeline;
  try {
    registration::prepare_pair(clouds[2], clouds[1], settings);  // rear -> front
    FAIL() << "expected a PipelineError";
  } catch (const registration::PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("pair rear -> front"), std::string::npos) << e.what();
  }
  // Named as the reference, the front LiDAR still gets the rear through the top one.
  registration::PipelineSettings named = settings;
  named.reference = "front";
  const auto star = registration::register_star(clouds, named);
  EXPECT_EQ(star.edges.back().source, "rear");
  EXPECT_EQ(star.edges.back().target, "top");
}

// A point of one scan is truly shared with another sensor when that sensor has a beam within
// `beam_tolerance` of its direction, it lies within that sensor's range, and nothing occludes it.
std::vector<bool> truly_seen(const core::Scan& scan_a, const Eigen::Isometry3d& T_world_a, const sim::SensorMount& b,
                             const Eigen::Isometry3d& T_world_b, const sim::RayCaster& caster) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr beams(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& beam : sim::scan_beams(b.model, b.window)) {
    beams->push_back(pcl::PointXYZ(beam.direction.x(), beam.direction.y(), beam.direction.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(beams);
  const double beam_tolerance = 1.1 * core::kPi / 180.0;  // half the VLP-16 ring spacing, and a bit
  std::vector<bool> seen(scan_a.size(), false);
  std::vector<int> index(1);
  std::vector<float> d2(1);
  for (std::size_t i = 0; i < scan_a.size(); ++i) {
    const Eigen::Vector3d p_world = T_world_a * Eigen::Vector3d(scan_a[i].x, scan_a[i].y, scan_a[i].z);
    const Eigen::Vector3d p_b = T_world_b.inverse() * p_world;
    const double range = p_b.norm();
    if (range < b.model.physics.min_range_m || range > b.model.physics.max_range_m) continue;
    const Eigen::Vector3d dir = p_b / range;
    tree.nearestKSearch(pcl::PointXYZ(dir.x(), dir.y(), dir.z()), 1, index, d2);
    if (std::sqrt(d2[0]) > beam_tolerance) continue;
    sim::Ray ray;
    ray.origin = T_world_b.translation().cast<float>();
    ray.direction = (p_world - T_world_b.translation()).normalized().cast<float>();
    const sim::RayHit hit = caster.cast(ray);
    seen[i] = hit.hit && hit.range_m > range - 0.1;
  }
  return seen;
}

class SharedPointsTest : public ::testing::TestWithParam<int> {};

// Seed 3's coarse extrinsics are 8 deg off between front and top: the hard case.
TEST_P(SharedPointsTest, AutomaticRegionsHoldNinetyPercentOfTheTrulySharedPoints) {
  ExperimentConfig cfg = auto_crop_config("auto");
  cfg.seed = static_cast<std::uint64_t>(GetParam());
  const ExperimentOutcome o = run_experiment(cfg);
  const scenes::Scene scene = scenes::build_scene(o.config.scene);
  const sim::RayCaster caster(scene);
  for (const auto& [a_name, b_name] : std::vector<std::pair<std::string, std::string>>{
           {"front", "top"}, {"top", "front"}, {"rear", "top"}, {"top", "rear"}}) {
    const SimulatedSensor& a = o.sensor(a_name);
    const SimulatedSensor& b = o.sensor(b_name);
    const Eigen::Isometry3d T_world_a = o.config.T_world_base * a.mount.T_base_sensor;
    const Eigen::Isometry3d T_world_b = o.config.T_world_base * b.mount.T_base_sensor;
    const std::vector<bool> shared = truly_seen(a.scan, T_world_a, b.mount, T_world_b, caster);

    // The automatic region, as the pipeline computes it: under the coarse (perturbed) extrinsics.
    registration::Cloud cloud_a;
    registration::Cloud cloud_b;
    for (const auto& p : a.scan) cloud_a.push_back(registration::Point(p.x, p.y, p.z));
    for (const auto& p : b.scan) cloud_b.push_back(registration::Point(p.x, p.y, p.z));
    const auto footprint_b = registration::SensorFootprint::from_cloud(cloud_b, o.config.pipeline.footprint);
    const auto a_base = registration::transformed(cloud_a, a.T_base_sensor_init);
    std::vector<bool> in_region(a.scan.size(), false);
    for (int i : registration::points_seen_by(*a_base, footprint_b, b.T_base_sensor_init)) in_region[i] = true;

    std::size_t shared_count = 0;
    std::size_t contained = 0;
    for (std::size_t i = 0; i < shared.size(); ++i) {
      shared_count += shared[i];
      contained += shared[i] && in_region[i];
    }
    ASSERT_GT(shared_count, 1000u) << a_name << " seen by " << b_name;
    EXPECT_GE(double(contained) / double(shared_count), 0.9)
        << a_name << " seen by " << b_name << ": " << contained << " of " << shared_count;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, SharedPointsTest, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace granary::experiment
