// Small analytic scenes for the simulator tests: planar quads, a closed box room, a tilted wall.
#pragma once

#include <Eigen/Geometry>

#include "granary/scenes/scene.hpp"

namespace granary::sim::testing {

// A rectangle of half sizes (hu, hv) centred at c, spanned by unit u and v, its plane registered.
inline int add_quad(scenes::Scene& scene, const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                    double hu, double hv, scenes::SemanticClass semantic = scenes::SemanticClass::kWall) {
  const Eigen::Vector3d n = u.cross(v).normalized();
  const int plane = scene.add_plane({n, -n.dot(c)});
  scene.add_polygon({c - hu * u - hv * v, c + hu * u - hv * v, c + hu * u + hv * v, c - hu * u + hv * v},
                    {semantic, plane, plane});
  return plane;
}

// A closed cube of half size h around the origin, walls only.
inline scenes::Scene box_room(double h) {
  scenes::Scene scene;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  add_quad(scene, h * X, Y, Z, h, h);
  add_quad(scene, -h * X, Y, Z, h, h);
  add_quad(scene, h * Y, X, Z, h, h);
  add_quad(scene, -h * Y, X, Z, h, h);
  add_quad(scene, h * Z, X, Y, h, h);
  add_quad(scene, -h * Z, X, Y, h, h);
  return scene;
}

}  // namespace granary::sim::testing
