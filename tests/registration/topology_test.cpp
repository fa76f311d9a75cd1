#include "granary/registration/topology.hpp"

#include <gtest/gtest.h>

#include "granary/core/units.hpp"
#include "granary/registration/pipeline.hpp"

namespace granary::registration {
namespace {

// A chain a - b - c - d plus a weak a - c link below the minimum.
const std::vector<SensorSummary> kSensors = {{"a", 1000, 10.0}, {"b", 1000, 50.0}, {"c", 1000, 20.0}, {"d", 1000, 5.0}};
const std::vector<PairOverlap> kOverlaps = {
    {"a", "b", 0.5, 0.4}, {"b", "c", 0.3, 0.6}, {"c", "d", 0.2, 0.2}, {"a", "c", 0.01, 0.9}};

TEST(TopologyTest, AutoPicksTheSensorOverlappingTheMostOthers) {
  // b and c both overlap two others; c's sum (0.3 + 0.2) loses to b's (0.4 + 0.3).
  const ReferenceChoice choice = choose_reference("auto", kSensors, kOverlaps, 0.05);
  EXPECT_EQ(choice.sensor, "b");
  EXPECT_EQ(choice.rule, "auto");
  EXPECT_NE(choice.reason.find("overlaps 2 of the other 3"), std::string::npos) << choice.reason;
}

TEST(TopologyTest, ByDensityAndNamedChoices) {
  EXPECT_EQ(choose_reference("by-density", kSensors, kOverlaps, 0.05).sensor, "b");
  EXPECT_EQ(choose_reference("d", kSensors, kOverlaps, 0.05).sensor, "d");
  EXPECT_THROW(choose_reference("e", kSensors, kOverlaps, 0.05), PipelineError);
}

TEST(TopologyTest, TreeUsesTheFewestHopsAndSkipsWeakPairs) {
  const std::vector<TreeEdge> edges = spanning_tree("a", kSensors, kOverlaps, 0.05);
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_EQ(edges[0].source, "b");
  EXPECT_EQ(edges[0].target, "a");
  EXPECT_EQ(edges[1].source, "c");  // a - c is below the minimum: through b
  EXPECT_EQ(edges[1].target, "b");
  EXPECT_EQ(edges[2].source, "d");
  EXPECT_EQ(edges[2].target, "c");
  EXPECT_DOUBLE_EQ(edges[1].overlap_ratio, 0.3);
  // With the weak link allowed, c hangs on a directly.
  EXPECT_EQ(spanning_tree("a", kSensors, kOverlaps, 0.005)[1].target, "a");
}

TEST(TopologyTest, ASensorOverlappingNothingIsNamed) {
  const std::vector<SensorSummary> sensors = {{"a", 1, 1}, {"b", 1, 1}, {"lonely", 1, 1}};
  const std::vector<PairOverlap> overlaps = {{"a", "b", 0.5, 0.5}, {"a", "lonely", 0.01, 0.0}};
  try {
    spanning_tree("a", sensors, overlaps, 0.05);
    FAIL() << "expected a PipelineError";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor 'lonely' overlaps no sensor connected to the reference 'a'"),
              std::string::npos)
        << e.what();
  }
}

TEST(FootprintTest, SeesInsideItsFieldOfViewAndRangeOnly) {
  // A sensor that saw a forward wedge: azimuth -30..30 deg, elevation -10..10 deg, up to 10 m.
  Cloud scan;
  for (int az = -30; az <= 30; ++az) {
    for (int el = -10; el <= 10; el += 2) {
      const double a = (az + 0.5) * core::kPi / 180, e = el * core::kPi / 180;  // bin centres
      scan.push_back(Point(10 * std::cos(e) * std::cos(a), 10 * std::cos(e) * std::sin(a), 10 * std::sin(e)));
    }
  }
  FootprintSettings settings;
  settings.angular_margin_rad = 2.0 * core::kPi / 180;
  const SensorFootprint fp = SensorFootprint::from_cloud(scan, settings);
  EXPECT_TRUE(fp.sees({5, 0, 0}));
  EXPECT_TRUE(fp.sees({5, 5 * std::tan(31 * core::kPi / 180), 0}));   // within the margin
  EXPECT_FALSE(fp.sees({5, 5 * std::tan(35 * core::kPi / 180), 0}));  // outside it
  EXPECT_FALSE(fp.sees({5, 0, 5 * std::tan(15 * core::kPi / 180)}));
  EXPECT_FALSE(fp.sees({-5, 0, 0}));  // behind
  EXPECT_FALSE(fp.sees({11, 0, 0}));  // beyond its farthest return + 0.5 m
  // 61 bins of 1 deg x (sin 10 - sin -10): the wedge's solid angle.
  EXPECT_NEAR(fp.solid_angle_sr(), 61 * (core::kPi / 180) * 2 * std::sin(10 * core::kPi / 180), 1e-3);
  EXPECT_NEAR(fp.density_per_sr(), scan.size() / fp.solid_angle_sr(), 1e-6);
}

}  // namespace
}  // namespace granary::registration
