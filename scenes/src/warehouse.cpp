#include "granary/scenes/warehouse.hpp"

#include <cmath>
#include <stdexcept>

#include "warehouse_parts.hpp"

namespace granary::scenes {
namespace {

void require(bool condition, const std::string& field, const std::string& expected) {
  if (!condition) throw std::invalid_argument(field + ": expected " + expected);
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

bool inside_hall(const WarehouseParams& p, double x, double y) {
  return std::abs(x) < p.length_m / 2 && std::abs(y) < p.width_m / 2;
}

void validate_on_wall(const WarehouseParams& p, WallSide side, double position_m, double half_extent_m,
                      const std::string& field) {
  const double half = (side == WallSide::kSouth || side == WallSide::kNorth) ? p.length_m / 2 : p.width_m / 2;
  require(std::abs(position_m) + half_extent_m < half, field, "a position on the wall, clear of its ends");
}

}  // namespace

std::string to_string(WallSide side) {
  switch (side) {
    case WallSide::kSouth:
      return "south";
    case WallSide::kNorth:
      return "north";
    case WallSide::kEast:
      return "east";
    case WallSide::kWest:
      return "west";
  }
  return "?";
}

std::string to_string(RoofShape shape) {
  switch (shape) {
    case RoofShape::kPitched:
      return "pitched";
    case RoofShape::kArched:
      return "arched";
    case RoofShape::kFlat:
      return "flat";
  }
  return "?";
}

std::string to_string(OpeningKind kind) {
  switch (kind) {
    case OpeningKind::kDoor:
      return "door";
    case OpeningKind::kWindow:
      return "window";
    case OpeningKind::kVent:
      return "vent";
  }
  return "?";
}

void WarehouseParams::validate() const {
  require(length_m > 0 && std::isfinite(length_m) && length_m <= 1000, "length_m", "a length in (0, 1000] m");
  require(width_m > 0 && std::isfinite(width_m) && width_m <= 500, "width_m", "a width in (0, 500] m");
  require(eave_height_m > 0 && std::isfinite(eave_height_m) && eave_height_m <= 100, "eave_height_m",
          "a height in (0, 100] m");
  require(ridge_height_m >= eave_height_m && std::isfinite(ridge_height_m) && ridge_height_m <= 150, "ridge_height_m",
          "a height not below eave_height_m");
  require(roof_segments >= 2 && roof_segments <= 256, "roof_segments", "an integer in [2, 256]");
  require(truss_spacing_m == 0.0 || (truss_spacing_m >= 1.0 && truss_spacing_m < length_m), "truss_spacing_m",
          "0 (no trusses) or a spacing in [1 m, length_m)");
  require(truss_size_m > 0.0 && truss_size_m < 1.0, "truss_size_m", "a size in (0, 1) m");
  require(purlins_per_side >= 0 && purlins_per_side <= 50, "purlins_per_side", "an integer in [0, 50]");
  require(column_spacing_m == 0.0 || column_spacing_m > column_size_m, "column_spacing_m",
          "0 (no columns) or a spacing larger than column_size_m");
  require(column_size_m > 0 && column_size_m < width_m / 4, "column_size_m",
          "a positive size below a quarter of the width");
  require(interior_column_rows >= 0 && interior_column_rows <= 20, "interior_column_rows", "an integer in [0, 20]");
  validate_grain_surface(grain, {-length_m / 2, -width_m / 2}, {length_m / 2, width_m / 2});
  for (std::size_t i = 0; i < openings.size(); ++i) {
    const auto& o = openings[i];
    require(o.width_m > 0 && o.height_m > 0, "openings.width_m", "a positive width and height");
    require(o.bottom_m >= 0 && o.bottom_m + o.height_m < eave_height_m, "openings.height_m",
            "an opening between the grain and the eaves");
    validate_on_wall(*this, o.wall, o.center_m, o.width_m / 2, "openings.center_m");
    for (std::size_t j = 0; j < i; ++j) {
      const auto& q = openings[j];
      const bool apart = q.wall != o.wall || std::abs(q.center_m - o.center_m) >= (q.width_m + o.width_m) / 2 ||
                         q.bottom_m >= o.bottom_m + o.height_m || o.bottom_m >= q.bottom_m + q.height_m;
      require(apart, "openings", "openings that do not overlap");
    }
  }
  for (const auto& b : boxes) {
    require((b.size_m.array() > 0).all(), "boxes.size_m", "positive sizes");
    require(inside_hall(*this, b.center_m.x(), b.center_m.y()), "boxes.center_m", "a centre inside the hall");
  }
  for (const auto& d : ducts) {
    require(d.radius_m > 0, "ducts.radius_m", "a positive radius");
    require((d.end_xy_m - d.start_xy_m).norm() > 0, "ducts", "distinct start and end");
    require(
        inside_hall(*this, d.start_xy_m.x(), d.start_xy_m.y()) && inside_hall(*this, d.end_xy_m.x(), d.end_xy_m.y()),
        "ducts", "ends inside the hall");
  }
  for (const auto& c : conveyors) {
    require(finite(c.start_m) && finite(c.end_m) && (c.end_m - c.start_m).norm() > 0.5, "conveyors",
            "distinct start and end, at least 0.5 m apart");
    require(inside_hall(*this, c.start_m.x(), c.start_m.y()) && inside_hall(*this, c.end_m.x(), c.end_m.y()),
            "conveyors", "ends inside the hall");
    require(
        c.start_m.z() >= 0.3 && c.end_m.z() >= 0.3 && c.start_m.z() < ridge_height_m && c.end_m.z() < ridge_height_m,
        "conveyors", "belt heights between 0.3 m and the ridge");
    require(c.width_m > 0 && c.width_m < 5, "conveyors.width_m", "a width in (0, 5) m");
  }
  for (const auto& l : ladders) {
    require(l.width_m > 0.2 && l.width_m < 2, "ladders.width_m", "a width in (0.2, 2) m");
    require(l.height_m > 0.5 && l.height_m <= eave_height_m, "ladders.height_m", "a height in (0.5 m, eave_height_m]");
    validate_on_wall(*this, l.wall, l.position_m, l.width_m / 2, "ladders.position_m");
  }
  for (const auto& l : lights) {
    require((l.size_m.array() > 0).all(), "lights.size_m", "positive sizes");
    require(inside_hall(*this, l.center_m.x(), l.center_m.y()) && l.center_m.z() > 0 && l.center_m.z() < ridge_height_m,
            "lights.center_m", "a point inside the hall, under the roof");
  }
  for (const auto& pipe : pipes) {
    require(pipe.radius_m > 0 && pipe.radius_m < 2, "pipes.radius_m", "a radius in (0, 2) m");
    require(finite(pipe.start_m) && finite(pipe.end_m) && (pipe.end_m - pipe.start_m).norm() > 0, "pipes",
            "distinct start and end");
  }
  for (const auto& w : walkways) {
    require(w.end_m > w.start_m, "walkways.end_m", "an end beyond the start");
    validate_on_wall(*this, w.wall, 0.5 * (w.start_m + w.end_m), 0.5 * (w.end_m - w.start_m), "walkways");
    require(w.height_m > 0.5 && w.height_m + 1.1 < eave_height_m, "walkways.height_m",
            "a deck height above 0.5 m with room for the handrail under the eaves");
    require(w.width_m > 0.3 && w.width_m < width_m / 4, "walkways.width_m", "a width in (0.3 m, width_m / 4)");
  }
  require(duct_segments >= 3 && duct_segments <= 256, "duct_segments", "an integer in [3, 256]");
}

// The parts in the order of the instance numbers warehouse.hpp promises; the order also fixes the
// face ids, and so the content hash.
Scene make_warehouse(const WarehouseParams& p) {
  p.validate();
  Scene scene;
  add_grain_surface(scene, p.grain, {-p.length_m / 2, -p.width_m / 2}, {p.length_m / 2, p.width_m / 2});
  for (WallSide side : {WallSide::kSouth, WallSide::kNorth, WallSide::kEast, WallSide::kWest}) add_wall(scene, p, side);
  add_roof(scene, p);
  add_columns(scene, p);
  int structure = add_trusses(scene, p, 0);
  structure = add_purlins(scene, p, structure);
  add_equipment(scene, p);
  structure = add_ladders(scene, p, structure);
  add_walkways(scene, p, structure);
  return scene;
}

}  // namespace granary::scenes
