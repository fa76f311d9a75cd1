#include "granary/scenes/scene_yaml.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/core/units.hpp"
#include "granary/core/yaml_text.hpp"

namespace granary::scenes {
namespace {

namespace fs = std::filesystem;

constexpr double kRadPerDeg = core::kPi / 180.0;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

template <class T>
void read_list(core::MapReader& r, const std::string& key, const std::string& expected, std::vector<T>& out,
               const std::function<T(core::MapReader&)>& read_one) {
  if (!r.has(key)) {
    r.node(key);
    return;
  }
  const YAML::Node list = r.node(key);
  if (!list.IsSequence()) r.fail(key, "expected a list of " + expected);
  out.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    core::MapReader item(r.file(), list[i], r.field(key) + "[" + std::to_string(i) + "]");
    out.push_back(read_one(item));
    item.reject_unknown();
  }
}

template <class E>
E read_enum(core::MapReader& r, const std::string& key, E fallback, const std::vector<E>& values) {
  std::vector<std::string> names;
  for (E v : values) names.push_back(scenes::to_string(v));
  const std::string text = r.text(key, scenes::to_string(fallback));
  for (E v : values) {
    if (scenes::to_string(v) == text) return v;
  }
  r.fail(key, "expected one of " + joined(names) + ", got '" + text + "'");
}

scenes::WallSide read_wall(core::MapReader& r, scenes::WallSide fallback) {
  using scenes::WallSide;
  return read_enum(r, "wall", fallback, {WallSide::kSouth, WallSide::kNorth, WallSide::kEast, WallSide::kWest});
}

double read_angle(core::MapReader& r, const std::string& key_deg, double fallback_rad) {
  return r.positive(key_deg, fallback_rad / kRadPerDeg) * kRadPerDeg;
}

double read_point(core::MapReader& m, const std::string& key, double fallback) { return m.number(key, fallback); }
Eigen::Vector2d read_point(core::MapReader& m, const std::string& key, const Eigen::Vector2d& fallback) {
  return m.vec2(key, fallback);
}
Eigen::Vector3d read_point(core::MapReader& m, const std::string& key, const Eigen::Vector3d& fallback) {
  return m.vec3(key, fallback);
}

// The two ends of a straight feature, start_m then end_m, over their defaults (points, or
// positions along a wall).
template <class Point>
void read_ends(core::MapReader& m, Point& start, Point& end) {
  start = read_point(m, "start_m", start);
  end = read_point(m, "end_m", end);
}

void read_grain(core::MapReader& g, scenes::GrainSurfaceParams& p) {
  p.seed = static_cast<std::uint64_t>(g.integer("seed", static_cast<int>(p.seed), 0));
  p.undulation_amplitude_m = g.non_negative("undulation_amplitude_m", p.undulation_amplitude_m);
  p.undulation_wavelength_m = g.positive("undulation_wavelength_m", p.undulation_wavelength_m);
  read_list<scenes::GrainPile>(g, "piles", "{center_m, height_m, repose_angle_deg}", p.piles, [](core::MapReader& m) {
    scenes::GrainPile pile;
    pile.center_xy_m = m.vec2("center_m", pile.center_xy_m);
    pile.height_m = m.positive("height_m", pile.height_m);
    pile.repose_angle_rad = read_angle(m, "repose_angle_deg", pile.repose_angle_rad);
    return pile;
  });
  read_list<scenes::GrainRidge>(g, "ridges", "{start_m, end_m, height_m, repose_angle_deg}", p.ridges,
                                [](core::MapReader& m) {
                                  scenes::GrainRidge ridge;
                                  read_ends(m, ridge.start_xy_m, ridge.end_xy_m);
                                  ridge.height_m = m.positive("height_m", ridge.height_m);
                                  ridge.repose_angle_rad = read_angle(m, "repose_angle_deg", ridge.repose_angle_rad);
                                  return ridge;
                                });
  read_list<scenes::RobotTrack>(g, "tracks", "{start_m, end_m, gauge_m, rut_width_m, depth_m}", p.tracks,
                                [](core::MapReader& m) {
                                  scenes::RobotTrack t;
                                  read_ends(m, t.start_xy_m, t.end_xy_m);
                                  t.gauge_m = m.positive("gauge_m", t.gauge_m);
                                  t.rut_width_m = m.positive("rut_width_m", t.rut_width_m);
                                  t.depth_m = m.positive("depth_m", t.depth_m);
                                  return t;
                                });
}

// The hall itself: its size, roof, trusses, columns and grain.
void read_hall(core::MapReader& r, scenes::WarehouseParams& p) {
  using scenes::RoofShape;
  p.length_m = r.positive("length_m", p.length_m);
  p.width_m = r.positive("width_m", p.width_m);
  p.eave_height_m = r.positive("eave_height_m", p.eave_height_m);
  p.ridge_height_m = r.positive("ridge_height_m", p.ridge_height_m);
  p.roof_shape = read_enum(r, "roof_shape", p.roof_shape, {RoofShape::kPitched, RoofShape::kArched, RoofShape::kFlat});
  p.roof_segments = r.integer("roof_segments", p.roof_segments, 2);
  p.truss_spacing_m = r.non_negative("truss_spacing_m", p.truss_spacing_m);
  p.truss_size_m = r.positive("truss_size_m", p.truss_size_m);
  p.purlins_per_side = r.integer("purlins_per_side", p.purlins_per_side, 0);
  p.column_spacing_m = r.non_negative("column_spacing_m", p.column_spacing_m);
  p.column_size_m = r.positive("column_size_m", p.column_size_m);
  p.interior_column_rows = r.integer("interior_column_rows", p.interior_column_rows, 0);
  p.grain.cell_m = r.positive("grain_cell_m", p.grain.cell_m);
  core::MapReader grain = core::child_map(r, "grain");
  read_grain(grain, p.grain);
  grain.reject_unknown();
}

void read_openings(core::MapReader& r, scenes::WarehouseParams& p) {
  using scenes::OpeningKind;
  read_list<scenes::WallOpening>(
      r, "openings", "{wall, kind, center_m, bottom_m, width_m, height_m}", p.openings, [](core::MapReader& m) {
        scenes::WallOpening o;
        o.wall = read_wall(m, o.wall);
        o.kind = read_enum(m, "kind", o.kind, {OpeningKind::kDoor, OpeningKind::kWindow, OpeningKind::kVent});
        o.center_m = m.number("center_m", o.center_m);
        o.bottom_m = m.non_negative("bottom_m", o.bottom_m);
        o.width_m = m.positive("width_m", o.width_m);
        o.height_m = m.positive("height_m", o.height_m);
        return o;
      });
}

// Equipment that runs straight from start_m to end_m with one size across (a duct's or pipe's
// radius, a conveyor's width), read over the type's defaults.
template <class T, class Point>
T read_run(core::MapReader& m, Point T::*start, Point T::*end, double T::*size, const std::string& size_key) {
  T item;
  read_ends(m, item.*start, item.*end);
  item.*size = m.positive(size_key, item.*size);
  return item;
}

// The equipment standing in the hall or fixed to its walls and roof.
void read_equipment(core::MapReader& r, scenes::WarehouseParams& p) {
  read_list<scenes::BoxEquipment>(r, "boxes", "{center_m, size_m}", p.boxes, [](core::MapReader& m) {
    scenes::BoxEquipment box;
    const Eigen::Vector2d c = m.vec2("center_m", box.center_m.head<2>());
    box.center_m = {c.x(), c.y(), 0.0};
    box.size_m = m.vec3("size_m", box.size_m);
    return box;
  });
  using scenes::ConveyorEquipment;
  using scenes::DuctEquipment;
  using scenes::PipeEquipment;
  read_list<DuctEquipment>(r, "ducts", "{start_m, end_m, radius_m}", p.ducts, [](core::MapReader& m) {
    return read_run(m, &DuctEquipment::start_xy_m, &DuctEquipment::end_xy_m, &DuctEquipment::radius_m, "radius_m");
  });
  read_list<ConveyorEquipment>(r, "conveyors", "{start_m, end_m, width_m}", p.conveyors, [](core::MapReader& m) {
    return read_run(m, &ConveyorEquipment::start_m, &ConveyorEquipment::end_m, &ConveyorEquipment::width_m, "width_m");
  });
  read_list<scenes::LadderEquipment>(r, "ladders", "{wall, position_m, height_m, width_m}", p.ladders,
                                     [](core::MapReader& m) {
                                       scenes::LadderEquipment l;
                                       l.wall = read_wall(m, l.wall);
                                       l.position_m = m.number("position_m", l.position_m);
                                       l.height_m = m.positive("height_m", l.height_m);
                                       l.width_m = m.positive("width_m", l.width_m);
                                       return l;
                                     });
  read_list<scenes::LightEquipment>(r, "lights", "{center_m, size_m}", p.lights, [](core::MapReader& m) {
    scenes::LightEquipment l;
    l.center_m = m.vec3("center_m", l.center_m);
    l.size_m = m.vec3("size_m", l.size_m);
    return l;
  });
  read_list<PipeEquipment>(r, "pipes", "{start_m, end_m, radius_m}", p.pipes, [](core::MapReader& m) {
    return read_run(m, &PipeEquipment::start_m, &PipeEquipment::end_m, &PipeEquipment::radius_m, "radius_m");
  });
  read_list<scenes::Walkway>(r, "walkways", "{wall, start_m, end_m, height_m, width_m}", p.walkways,
                             [](core::MapReader& m) {
                               scenes::Walkway w;
                               w.wall = read_wall(m, w.wall);
                               read_ends(m, w.start_m, w.end_m);
                               w.height_m = m.positive("height_m", w.height_m);
                               w.width_m = m.positive("width_m", w.width_m);
                               return w;
                             });
}

void read_warehouse(core::MapReader& r, scenes::WarehouseParams& p) {
  read_hall(r, p);
  read_openings(r, p);
  read_equipment(r, p);
  p.duct_segments = r.integer("duct_segments", p.duct_segments, 3);
  core::validated(r, [&] { p.validate(); });
}

void read_silo(core::MapReader& r, scenes::SiloParams& p) {
  p.radius_m = r.positive("radius_m", p.radius_m);
  p.wall_height_m = r.positive("wall_height_m", p.wall_height_m);
  p.depth_below_m = r.non_negative("depth_below_m", p.depth_below_m);
  p.roof_height_m = r.non_negative("roof_height_m", p.roof_height_m);
  p.hopper_depth_m = r.positive("hopper_depth_m", p.hopper_depth_m);
  p.outlet_radius_m = r.positive("outlet_radius_m", p.outlet_radius_m);
  p.surface_cone_height_m = r.number("surface_cone_height_m", p.surface_cone_height_m);
  p.repose_angle_rad = read_angle(r, "repose_angle_deg", p.repose_angle_rad);
  p.segments = r.integer("segments", p.segments, 8);
  p.grain_cell_m = r.positive("grain_cell_m", p.grain_cell_m);
  p.ladder = r.boolean("ladder", p.ladder);
  p.hatch = r.boolean("hatch", p.hatch);
  p.cables = r.integer("cables", p.cables, 0);
  p.cable_radius_m = r.positive("cable_radius_m", p.cable_radius_m);
  core::validated(r, [&] { p.validate(); });
}

void read_mesh_options(core::MapReader& r, scenes::MeshFileOptions& m, const std::string& base_dir) {
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() || base_dir.empty() ? p : (fs::path(base_dir) / p).string();
  };
  m.path = resolve(r.text("path", m.path));
  if (!fs::is_regular_file(m.path)) r.fail("path", "expected an existing mesh file, got '" + m.path + "'");
  if (r.has("labels")) {
    m.labels_path = resolve(r.text("labels", ""));
    if (!fs::is_regular_file(m.labels_path)) {
      r.fail("labels", "expected an existing label file, got '" + m.labels_path + "'");
    }
  } else {
    r.node("labels");
  }
  if (r.has("unit")) {
    const std::string unit = r.text("unit", "m");
    m.unit_scale_m = metres_per_unit(unit);
    if (m.unit_scale_m == 0.0) r.fail("unit", "expected one of m, dm, cm, mm, in, ft, got '" + unit + "'");
  } else {
    r.node("unit");
  }
  const std::string up = r.text("up_axis", m.up_axis == scenes::UpAxis::kY ? "y" : "z");
  if (up != "z" && up != "y") r.fail("up_axis", "expected z or y, got '" + up + "'");
  m.up_axis = up == "y" ? scenes::UpAxis::kY : scenes::UpAxis::kZ;
}

scenes::SceneSpec parse_scene_document(const YAML::Node& root, const std::string& source) {
  if (!root || root.IsNull())
    throw core::ConfigError(source, 0, "", "expected a YAML map of scene fields, got an empty document");
  scenes::SceneSpec spec;
  spec.warehouse = scenes::WarehouseParams{};
  core::MapReader r(source, root, "");
  const fs::path parent = fs::path(source).parent_path();
  read_scene_block(r, spec, fs::exists(source) ? parent.string() : "");
  return spec;
}

template <class F>
auto with_yaml_errors(const std::string& source, F&& f) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "invalid YAML: " + e.msg);
  }
}

}  // namespace

double metres_per_unit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "dm") return 0.1;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "in") return 0.0254;
  if (unit == "ft") return 0.3048;
  return 0.0;
}

void read_scene_block(core::MapReader& r, scenes::SceneSpec& spec, const std::string& base_dir) {
  if (r.has("preset") && r.has("path")) r.fail("path", "expected either preset or path, not both");
  // Read last into the spec, whatever the block resets: the position belongs to this block's scene.
  std::optional<Eigen::Vector3d> robot_xyz_m;
  if (r.has("robot_xyz_m")) robot_xyz_m = r.vec3("robot_xyz_m", Eigen::Vector3d::Zero());
  if (r.has("preset")) {
    const std::string name = r.text("preset", "");
    if (!scenes::preset_yaml(name)) {
      r.fail("preset", "expected one of " + joined(scenes::preset_names()) + ", got '" + name + "'");
    }
    spec = preset_scene(name);
  } else {
    r.node("preset");
  }
  if (r.has("path")) {
    if (r.has("type")) r.fail("type", "expected no generator type with a mesh path");
    spec = scenes::SceneSpec{};
    spec.kind = scenes::SceneSpec::Kind::kMeshFile;
    read_mesh_options(r, spec.mesh, base_dir);
    spec.robot_xyz_m = robot_xyz_m;
    r.reject_unknown();
    return;
  }
  r.node("path");
  const std::string current = spec.kind == scenes::SceneSpec::Kind::kSilo ? "silo" : "warehouse";
  const std::string type = r.text("type", spec.kind == scenes::SceneSpec::Kind::kMeshFile ? "warehouse" : current);
  if (type != "warehouse" && type != "silo") r.fail("type", "expected warehouse or silo, got '" + type + "'");
  if (type != current || spec.kind == scenes::SceneSpec::Kind::kMeshFile) {  // a generator of its own defaults
    const std::string preset = spec.preset;
    spec = scenes::SceneSpec{};
    spec.preset = preset;
  }
  if (robot_xyz_m) spec.robot_xyz_m = robot_xyz_m;
  if (type == "silo") {
    spec.kind = scenes::SceneSpec::Kind::kSilo;
    read_silo(r, spec.silo);
  } else {
    spec.kind = scenes::SceneSpec::Kind::kWarehouse;
    read_warehouse(r, spec.warehouse);
  }
  r.reject_unknown();
}

scenes::SceneSpec preset_scene(const std::string& name) {
  const char* text = scenes::preset_yaml(name);
  if (!text) {
    throw core::ConfigError(
        name, 0, "",
        "expected a preset name (one of " + joined(scenes::preset_names()) + "), a SCENE.yaml or a mesh file");
  }
  const std::string source = "scenes/presets/" + name + ".yaml";
  scenes::SceneSpec spec =
      with_yaml_errors(source, [&] { return parse_scene_document(core::parse_yaml(text, source), source); });
  spec.preset = name;
  return spec;
}

scenes::SceneSpec parse_scene_yaml(const std::string& yaml_text, const std::string& source_name) {
  return with_yaml_errors(source_name,
                          [&] { return parse_scene_document(core::parse_yaml(yaml_text, source_name), source_name); });
}

scenes::SceneSpec load_scene_yaml(const std::string& path) {
  return parse_scene_yaml(core::read_text_file(path, "scene file"), path);
}

scenes::SceneSpec scene_spec_from_argument(const std::string& argument) {
  if (scenes::preset_yaml(argument)) return preset_scene(argument);
  std::string ext = fs::path(argument).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") return load_scene_yaml(argument);
  if (ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off") {
    scenes::SceneSpec spec;
    spec.kind = scenes::SceneSpec::Kind::kMeshFile;
    spec.mesh.path = argument;
    return spec;
  }
  return preset_scene(argument);  // throws, listing the presets
}

}  // namespace granary::scenes
