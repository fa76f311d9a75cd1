// experiments/four_lidar.yaml is the rig where the reference rule matters (issue 16, item 7):
// its overlap graph has a cycle, and `auto` and `by-density` build different trees from it.
// Seeds 430-431: no study, no tuning and no other test uses them.
#include <gtest/gtest.h>

#include <algorithm>

#include "granary/experiment/experiment.hpp"
#include "granary/experiment/experiment_runner.hpp"
#include "granary/registration/pipeline.hpp"
#include "granary/scenes/scene_spec.hpp"

namespace granary::experiment {
namespace {

struct Graph {
  std::vector<registration::PairOverlap> overlaps;
  std::vector<registration::SensorSummary> summaries;
};

// The overlap graph the pipeline builds from the simulated clouds and the coarse extrinsics.
Graph overlap_graph(const ExperimentConfig& config) {
  const scenes::Scene scene = scenes::build_scene(config.scene);
  const std::vector<SimulatedSensor> simulated = simulate_sensors(config, scene);
  std::vector<registration::SensorCloud> clouds;
  for (const auto& s : simulated) {
    auto cloud = pcl::make_shared<registration::Cloud>();
    for (const auto& p : s.scan) cloud->push_back(registration::Point(p.x, p.y, p.z));
    clouds.push_back({s.mount.name, cloud, s.T_base_sensor_init});
  }
  const auto footprints = registration::learn_footprints(clouds, config.pipeline.footprint);
  Graph g;
  g.overlaps = registration::measure_overlaps(clouds, footprints);
  for (std::size_t i = 0; i < clouds.size(); ++i)
    g.summaries.push_back({clouds[i].name, clouds[i].cloud->size(), footprints[i].density_per_sr()});
  return g;
}

double overlap(const Graph& g, const std::string& a, const std::string& b) {
  for (const auto& o : g.overlaps) {
    if ((o.a == a && o.b == b) || (o.a == b && o.b == a)) return o.ratio();
  }
  return 0.0;
}

std::vector<std::string> edges_text(const std::vector<registration::TreeEdge>& tree) {
  std::vector<std::string> out;
  for (const auto& e : tree) out.push_back(e.source + "->" + e.target);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ReferenceRuleTest, AutoAndByDensityBuildDifferentTreesOnTheFourLidarRig) {
  for (const std::uint64_t seed : {430u, 431u}) {
    ExperimentConfig config = load_experiment(std::string(GRANARY_SOURCE_DIR) + "/experiments/four_lidar.yaml");
    config.seed = seed;
    const Graph g = overlap_graph(config);
    const double min_ratio = config.pipeline.min_overlap_ratio;
    // The cycle top - front - side, and rear seen by top alone.
    for (const auto& [a, b] : {std::pair<std::string, std::string>{"top", "front"}, {"top", "side"},
                               {"front", "side"}, {"top", "rear"}}) {
      EXPECT_GE(overlap(g, a, b), min_ratio) << a << "-" << b << ", seed " << seed;
    }
    EXPECT_LT(overlap(g, "front", "rear"), min_ratio) << "seed " << seed;
    EXPECT_LT(overlap(g, "side", "rear"), min_ratio) << "seed " << seed;

    const auto by_overlap = registration::choose_reference("auto", g.summaries, g.overlaps, min_ratio);
    const auto by_density = registration::choose_reference("by-density", g.summaries, g.overlaps, min_ratio);
    EXPECT_EQ(by_overlap.sensor, "top") << by_overlap.reason;
    EXPECT_EQ(by_density.sensor, "front") << by_density.reason;
    const auto tree_auto = edges_text(registration::spanning_tree(by_overlap.sensor, g.summaries, g.overlaps, min_ratio));
    const auto tree_density =
        edges_text(registration::spanning_tree(by_density.sensor, g.summaries, g.overlaps, min_ratio));
    EXPECT_NE(tree_auto, tree_density) << "seed " << seed;
    EXPECT_EQ(tree_auto, (std::vector<std::string>{"front->top", "rear->top", "side->top"})) << "seed " << seed;
    EXPECT_EQ(tree_density, (std::vector<std::string>{"rear->top", "side->front", "top->front"})) << "seed " << seed;
  }
}

}  // namespace
}  // namespace granary::experiment
