#include "granary/sim/lidar_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "granary/core/pose.hpp"
#include "granary/sim/lidar_catalogue.hpp"

namespace granary::sim {
namespace {

double elevation(const Eigen::Vector3d& d) { return std::atan2(d.z(), std::hypot(d.x(), d.y())); }

TEST(LidarModelTest, Vlp16FiresSixteenLasersAtEighteenHundredAzimuths) {
  const auto beams = scan_beams((*lidar_model_by_name("vlp16")));
  ASSERT_EQ(beams.size(), 16u * 1800u);
  // The datasheet's firing order: -15, 1, -13, 3, ... deg; ring = elevation rank.
  EXPECT_NEAR(core::rad_to_deg(elevation(beams[0].direction)), -15.0, 1e-5);
  EXPECT_NEAR(core::rad_to_deg(elevation(beams[1].direction)), 1.0, 1e-5);
  EXPECT_EQ(beams[0].ring, 0);
  EXPECT_EQ(beams[1].ring, 8);
  EXPECT_EQ(beams[15].ring, 15);
  // 0.2 deg between columns, 0.1 s per revolution.
  EXPECT_NEAR(core::rad_to_deg(std::atan2(beams[16].direction.y(), beams[16].direction.x())), 0.2, 1e-5);
  EXPECT_NEAR(beams.back().time_s, 0.1 * 1799 / 1800, 1e-6);
}

TEST(LidarModelTest, AzimuthWindowKeepsItsShareOfColumns) {
  AzimuthWindow window{core::deg_to_rad(-110.0), core::deg_to_rad(110.0)};
  const auto beams = scan_beams((*lidar_model_by_name("vlp16")), window);
  // 0.2 deg columns in [-110, 110] inclusive: 1101.
  EXPECT_EQ(beams.size(), 16u * 1101u);
  for (const auto& b : beams) {
    EXPECT_LE(std::abs(std::atan2(b.direction.y(), b.direction.x())), core::deg_to_rad(110.0) + 1e-6);
  }
}

TEST(LidarModelTest, RisleyPatternStaysInsideTheCircularFov) {
  const LidarModel m = (*lidar_model_by_name("livox_mid70"));
  const auto beams = scan_beams(m);
  EXPECT_EQ(beams.size(), static_cast<std::size_t>(m.risley.point_rate_hz * m.risley.integration_time_s));
  double widest = 0.0;
  for (const auto& b : beams) {
    EXPECT_NEAR(b.direction.norm(), 1.0, 1e-12);  // float beams, renormalised
    widest = std::max(widest, std::acos(b.direction.x()));
  }
  EXPECT_LE(core::rad_to_deg(widest), 70.4 / 2 + 1e-5);  // float beams
  EXPECT_GT(core::rad_to_deg(widest), 70.4 / 2 - 0.5);   // and it does reach the edge
}

// Angular position of a forward beam in the angle plane around the boresight (radians).
Eigen::Vector2d angle_plane(const Eigen::Vector3d& d) {
  const double off = std::acos(std::clamp(d.x(), -1.0, 1.0));
  const double around = std::atan2(d.z(), d.y());
  return {off * std::cos(around), off * std::sin(around)};
}

// Share of 0.5 x 0.5 deg cells inside `inside` that hold at least one beam.
template <class Inside>
double coverage(const std::vector<Beam>& beams, double half_u_deg, double half_v_deg, Inside inside) {
  const int nu = static_cast<int>(2 * half_u_deg / 0.5), nv = static_cast<int>(2 * half_v_deg / 0.5);
  std::vector<char> hit(nu * nv, 0);
  for (const auto& b : beams) {
    const Eigen::Vector2d a = angle_plane(b.direction) * (180.0 / core::kPi);
    const int i = static_cast<int>((a.x() + half_u_deg) / 0.5), j = static_cast<int>((a.y() + half_v_deg) / 0.5);
    if (i >= 0 && i < nu && j >= 0 && j < nv) hit[i * nv + j] = 1;
  }
  int cells = 0, covered = 0;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = -half_u_deg + 0.5 * (i + 0.5), v = -half_v_deg + 0.5 * (j + 0.5);
      if (!inside(u, v)) continue;
      ++cells;
      covered += hit[i * nv + j];
    }
  }
  return static_cast<double>(covered) / cells;
}

TEST(LidarModelTest, RisleyCoverageOfTheMid70GrowsWithIntegrationTime) {
  LidarModel m = (*lidar_model_by_name("livox_mid70"));
  auto in_circle = [](double u, double v) { return std::hypot(u, v) < 70.4 / 2 - 0.5; };
  std::vector<double> cover;
  for (const double t : {0.1, 0.2, 0.5, 1.0}) {
    m.risley.integration_time_s = t;
    cover.push_back(coverage(scan_beams(m), 35.2, 35.2, in_circle));
  }
  for (std::size_t i = 1; i < cover.size(); ++i) EXPECT_GT(cover[i], cover[i - 1]) << i;
  EXPECT_LT(cover.front(), 0.8);  // a 0.1 s frame leaves holes in the rosette
  EXPECT_GT(cover.back(), 0.9);   // one second nearly fills the field of view, as Livox publish
}

TEST(LidarModelTest, AviaStaysInsideItsSeventyBySeventySevenDegreeField) {
  LidarModel m = (*lidar_model_by_name("livox_avia"));
  m.risley.integration_time_s = 1.0;
  const auto beams = scan_beams(m);
  Eigen::Vector2d widest = Eigen::Vector2d::Zero();
  for (const auto& b : beams) widest = widest.cwiseMax(angle_plane(b.direction).cwiseAbs() * (180.0 / core::kPi));
  EXPECT_LE(widest.x(), 70.4 / 2 + 1e-3);
  EXPECT_LE(widest.y(), 77.2 / 2 + 1e-3);
  EXPECT_GT(widest.x(), 70.4 / 2 - 0.5);
  EXPECT_GT(widest.y(), 77.2 / 2 - 0.5);
  std::set<int> rings;
  for (const auto& b : beams) rings.insert(b.ring);
  EXPECT_EQ(rings.size(), 6u);  // six lines
  auto in_field = [](double u, double v) {
    return std::abs(u) < 34.7 && std::hypot(u, std::max(0.0, std::abs(v) - 3.4)) < 34.7;
  };
  m.risley.integration_time_s = 0.1;
  const double short_frame = coverage(scan_beams(m), 35.2, 38.6, in_field);
  m.risley.integration_time_s = 1.0;
  EXPECT_GT(coverage(beams, 35.2, 38.6, in_field), short_frame);
}

TEST(LidarModelTest, Mid360CoversTheFullCircleBetweenMinusSevenAndFiftyTwoDegrees) {
  const auto beams = scan_beams((*lidar_model_by_name("livox_mid360")));
  double lowest = 90, highest = -90;
  std::vector<int> sectors(36, 0);
  for (const auto& b : beams) {
    const double e = core::rad_to_deg(std::asin(std::clamp(b.direction.z(), -1.0, 1.0)));
    lowest = std::min(lowest, e);
    highest = std::max(highest, e);
    const double az = core::rad_to_deg(std::atan2(b.direction.y(), b.direction.x())) + 180.0;
    ++sectors[std::min(35, static_cast<int>(az / 10.0))];
  }
  EXPECT_GE(lowest, -7.0 - 1e-3);
  EXPECT_LE(highest, 52.0 + 1e-3);
  EXPECT_LT(lowest, -6.0);
  EXPECT_GT(highest, 51.0);
  for (int s = 0; s < 36; ++s) EXPECT_GT(sectors[s], 200) << "azimuth sector " << s;
}

TEST(LidarModelTest, PrismDeviationIsSnellsLawThroughTheWedge) {
  RisleyPrism p;
  p.wedge_angle_rad = core::deg_to_rad(18.0);
  p.refractive_index = 1.8;
  // n sin(a) = sin(a + delta) at the exit face, normal incidence at the entry face.
  EXPECT_NEAR(std::sin(p.wedge_angle_rad + p.deviation()), 1.8 * std::sin(p.wedge_angle_rad), 1e-12);
  EXPECT_NEAR(core::rad_to_deg(p.deviation()), 15.80, 0.01);
}

TEST(LidarModelTest, CatalogueNamesResolve) {
  for (const auto& name : lidar_model_names()) {
    const auto m = lidar_model_by_name(name);
    ASSERT_TRUE(m.has_value()) << name;
    EXPECT_EQ(m->name, name);
    EXPECT_NO_THROW(m->validate());
  }
  EXPECT_FALSE(lidar_model_by_name("vlp-17").has_value());
  EXPECT_EQ(lidar_model_by_name("livox_mid70")->density, Density::kDense);
  EXPECT_EQ(lidar_model_by_name("rs16")->density, Density::kSparse);
}

TEST(LidarModelTest, InvalidModelsAreRejected) {
  LidarModel m = (*lidar_model_by_name("vlp16"));
  m.physics.max_range_m = 0.1;  // below min_range_m
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = (*lidar_model_by_name("vlp16"));
  m.spinning.elevations_rad.clear();
  EXPECT_THROW(scan_beams(m), std::invalid_argument);
}

}  // namespace
}  // namespace granary::sim
