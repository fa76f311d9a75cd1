// Primitives from which procedural scenes are assembled: planar polygons with their analytic
// plane, boxes, cylinders and flat grids, each face labelled with its truth.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "granary/scenes/scene.hpp"

namespace granary::scenes {

// The plane through a convex polygon given counter-clockwise from its visible side.
Plane plane_of_polygon(const std::vector<Eigen::Vector3d>& vertices);

// Adds a planar polygon on a new analytic plane; returns the plane id.
int add_planar_polygon(Scene& scene, const std::vector<Eigen::Vector3d>& vertices, SemanticClass semantic,
                       int instance);

// Adds a polygon on an existing plane (for a wall made of several pieces).
void add_polygon_on_plane(Scene& scene, const std::vector<Eigen::Vector3d>& vertices, SemanticClass semantic,
                          int instance, int plane_id);

// An axis-aligned box with outward faces, each on its own plane. The bottom face is left out
// when the box stands on the ground.
void add_box(Scene& scene, const Eigen::AlignedBox3d& box, SemanticClass semantic, int instance,
             bool with_bottom = false);

// A closed cylinder from `start` to `end` (outward faces). The side is curved and carries no
// plane; each end cap gets one.
void add_cylinder(Scene& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& end, double radius_m, int segments,
                  SemanticClass semantic, int instance);

// A horizontal rectangle at height z, facing up, split into cells of about `cell_m`, all on
// one plane; returns the plane id.
int add_horizontal_grid(Scene& scene, const Eigen::Vector2d& min_xy, const Eigen::Vector2d& max_xy, double z,
                        double cell_m, SemanticClass semantic, int instance);

// A straight beam of rectangular cross-section from `start` to `end`: `width_m` across, in the
// direction of up_hint x axis, and `height_m` along the remaining axis. Six planar faces, outward.
void add_beam(Scene& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& end, double width_m, double height_m,
              const Eigen::Vector3d& up_hint, SemanticClass semantic, int instance);

// A planar convex polygon oriented so that its visible side faces `towards` (a point).
int add_planar_polygon_facing(Scene& scene, std::vector<Eigen::Vector3d> vertices, const Eigen::Vector3d& towards,
                              SemanticClass semantic, int instance);

}  // namespace granary::scenes
