// Test fixture: a seeded point cloud of a plane-rich room (floor, four walls, a box, a pillar),
// for registration tests with known answers.
#pragma once

#include <random>

#include "granary/registration/cloud.hpp"

namespace granary::registration::testing {

// Points sampled uniformly (seeded) on the room's surfaces, with Gaussian noise of sigma_m.
inline Cloud::Ptr synthetic_room(unsigned seed, std::size_t points, double sigma_m = 0.005) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma_m);
  auto cloud = pcl::make_shared<Cloud>();
  const double hx = 6.0, hy = 4.0, h = 3.0;
  for (std::size_t i = 0; i < points; ++i) {
    const int surface = static_cast<int>(u(rng) * 8);
    const double a = u(rng), b = u(rng);
    Eigen::Vector3d p;
    switch (surface) {
      case 0:
      case 1:
        p = {-hx + 2 * hx * a, -hy + 2 * hy * b, 0.0};
        break;  // floor, twice as dense
      case 2:
        p = {hx, -hy + 2 * hy * a, h * b};
        break;
      case 3:
        p = {-hx, -hy + 2 * hy * a, h * b};
        break;
      case 4:
        p = {-hx + 2 * hx * a, hy, h * b};
        break;
      case 5:
        p = {-hx + 2 * hx * a, -hy, h * b};
        break;
      case 6:
        p = {1.0 + a, -1.0, 1.5 * b};
        break;  // a box face
      default:
        p = {-2.0, 1.0 + 0.8 * a, 2.0 * b};
        break;  // a pillar face
    }
    p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    cloud->push_back(Point(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  return cloud;
}

}  // namespace granary::registration::testing
