#include "granary/scenes/mesh_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "granary/core/units.hpp"

namespace granary::scenes {

Plane plane_of_polygon(const std::vector<Eigen::Vector3d>& vertices) {
  if (vertices.size() < 3) throw std::invalid_argument("plane_of_polygon: fewer than 3 vertices");
  // Newell's method: robust for any planar polygon, whichever three vertices are collinear.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& a = vertices[i];
    const auto& b = vertices[(i + 1) % vertices.size()];
    normal += a.cross(b);
    centroid += a;
  }
  centroid /= static_cast<double>(vertices.size());
  if (normal.norm() < 1e-12) throw std::invalid_argument("plane_of_polygon: degenerate polygon");
  Plane plane;
  plane.normal = normal.normalized();
  plane.offset = -plane.normal.dot(centroid);
  return plane;
}

int add_planar_polygon(Scene& scene, const std::vector<Eigen::Vector3d>& vertices, SemanticClass semantic,
                       int instance) {
  const int plane_id = scene.add_plane(plane_of_polygon(vertices));
  add_polygon_on_plane(scene, vertices, semantic, instance, plane_id);
  return plane_id;
}

void add_polygon_on_plane(Scene& scene, const std::vector<Eigen::Vector3d>& vertices, SemanticClass semantic,
                          int instance, int plane_id) {
  scene.add_polygon(vertices, FaceTruth{semantic, instance, plane_id});
}

void add_box(Scene& scene, const Eigen::AlignedBox3d& box, SemanticClass semantic, int instance, bool with_bottom) {
  const Eigen::Vector3d a = box.min();
  const Eigen::Vector3d b = box.max();
  auto corner = [&](int i, int j, int k) {
    return Eigen::Vector3d(i ? b.x() : a.x(), j ? b.y() : a.y(), k ? b.z() : a.z());
  };
  // Each face counter-clockwise seen from outside.
  const std::vector<std::vector<Eigen::Vector3d>> faces = {
      {corner(1, 0, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, 0, 1)},  // +x
      {corner(0, 1, 0), corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1)},  // -x
      {corner(1, 1, 0), corner(0, 1, 0), corner(0, 1, 1), corner(1, 1, 1)},  // +y
      {corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1)},  // -y
      {corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1)},  // +z
  };
  for (const auto& f : faces) add_planar_polygon(scene, f, semantic, instance);
  if (with_bottom) {
    add_planar_polygon(scene, {corner(0, 0, 0), corner(0, 1, 0), corner(1, 1, 0), corner(1, 0, 0)}, semantic, instance);
  }
}

void add_cylinder(Scene& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& end, double radius_m, int segments,
                  SemanticClass semantic, int instance) {
  const Eigen::Vector3d axis = end - start;
  if (axis.norm() < 1e-9 || radius_m <= 0.0 || segments < 3) {
    throw std::invalid_argument("add_cylinder: degenerate cylinder");
  }
  const Eigen::Vector3d w = axis.normalized();
  const Eigen::Vector3d u = w.unitOrthogonal();
  const Eigen::Vector3d v = w.cross(u);
  std::vector<Eigen::Vector3d> ring0;
  std::vector<Eigen::Vector3d> ring1;
  for (int i = 0; i < segments; ++i) {
    const double phi = 2.0 * core::kPi * i / segments;
    const Eigen::Vector3d r = radius_m * (std::cos(phi) * u + std::sin(phi) * v);
    ring0.push_back(start + r);
    ring1.push_back(end + r);
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    scene.add_polygon({ring0[i], ring0[j], ring1[j], ring1[i]}, FaceTruth{semantic, instance, kNoPlane});
  }
  // Caps: the end cap faces +w (counter-clockwise as generated), the start cap -w.
  add_planar_polygon(scene, ring1, semantic, instance);
  add_planar_polygon(scene, std::vector<Eigen::Vector3d>(ring0.rbegin(), ring0.rend()), semantic, instance);
}

int add_horizontal_grid(Scene& scene, const Eigen::Vector2d& min_xy, const Eigen::Vector2d& max_xy, double z,
                        double cell_m, SemanticClass semantic, int instance) {
  if (!(cell_m > 0.0) || !(max_xy.array() > min_xy.array()).all()) {
    throw std::invalid_argument("add_horizontal_grid: empty grid");
  }
  Plane plane;
  plane.normal = Eigen::Vector3d::UnitZ();
  plane.offset = -z;
  const int plane_id = scene.add_plane(plane);
  const Eigen::Vector2d extent = max_xy - min_xy;
  const int nx = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_m)));
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x0 = min_xy.x() + extent.x() * i / nx;
      const double x1 = min_xy.x() + extent.x() * (i + 1) / nx;
      const double y0 = min_xy.y() + extent.y() * j / ny;
      const double y1 = min_xy.y() + extent.y() * (j + 1) / ny;
      add_polygon_on_plane(scene, {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}}, semantic, instance, plane_id);
    }
  }
  return plane_id;
}

int add_planar_polygon_facing(Scene& scene, std::vector<Eigen::Vector3d> vertices, const Eigen::Vector3d& towards,
                              SemanticClass semantic, int instance) {
  Plane plane = plane_of_polygon(vertices);
  if (plane.signed_distance(towards) < 0.0) {
    std::reverse(vertices.begin(), vertices.end());
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  const int plane_id = scene.add_plane(plane);
  add_polygon_on_plane(scene, vertices, semantic, instance, plane_id);
  return plane_id;
}

void add_beam(Scene& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& end, double width_m, double height_m,
              const Eigen::Vector3d& up_hint, SemanticClass semantic, int instance) {
  const Eigen::Vector3d axis = end - start;
  if (axis.norm() < 1e-9 || !(width_m > 0.0) || !(height_m > 0.0)) {
    throw std::invalid_argument("add_beam: degenerate beam");
  }
  const Eigen::Vector3d w = axis.normalized();
  Eigen::Vector3d s = up_hint.cross(w);
  s = s.norm() < 1e-9 ? w.unitOrthogonal() : s.normalized();
  const Eigen::Vector3d u = w.cross(s);
  const Eigen::Vector3d hs = 0.5 * width_m * s;
  const Eigen::Vector3d hu = 0.5 * height_m * u;
  const Eigen::Vector3d centre = 0.5 * (start + end);
  auto corner = [&](const Eigen::Vector3d& base, int i, int j) {
    return Eigen::Vector3d(base + (i ? hs : -hs) + (j ? hu : -hu));
  };
  // A face faces away from the beam's centre: "towards" a point beyond the face.
  auto face = [&](std::vector<Eigen::Vector3d> quad) {
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (const auto& q : quad) mid += q / 4.0;
    add_planar_polygon_facing(scene, std::move(quad), mid + (mid - centre), semantic, instance);
  };
  face({corner(start, 0, 0), corner(end, 0, 0), corner(end, 0, 1), corner(start, 0, 1)});
  face({corner(start, 1, 0), corner(end, 1, 0), corner(end, 1, 1), corner(start, 1, 1)});
  face({corner(start, 0, 0), corner(end, 0, 0), corner(end, 1, 0), corner(start, 1, 0)});
  face({corner(start, 0, 1), corner(end, 0, 1), corner(end, 1, 1), corner(start, 1, 1)});
  face({corner(start, 0, 0), corner(start, 1, 0), corner(start, 1, 1), corner(start, 0, 1)});
  face({corner(end, 0, 0), corner(end, 1, 0), corner(end, 1, 1), corner(end, 0, 1)});
}

}  // namespace granary::scenes
