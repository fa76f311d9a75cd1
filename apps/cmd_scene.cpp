// granary scene generate|info|render: build a preset or scene file into a mesh with its labels,
// report on a mesh (size, area per class, faults), and draw a scene through the ray caster.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "granary/core/config_error.hpp"
#include "granary/scenes/mesh_file.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"
#include "granary/sim/render.hpp"

namespace granary::apps {
namespace {

struct SceneOptions {
  std::string scene;  // PRESET, SCENE.yaml or a mesh file
  std::string out;
  std::string labels;
  std::string unit = "m";
  std::string up_axis = "z";
  std::string view = "iso";
  int width_px = 640;
  int height_px = 400;
};

scenes::SceneSpec spec_of(const SceneOptions& o) {
  scenes::SceneSpec spec = scenes::scene_spec_from_argument(o.scene);
  const bool mesh = spec.kind == scenes::SceneSpec::Kind::kMeshFile;
  if (!mesh && (!o.labels.empty() || o.unit != "m" || o.up_axis != "z")) {
    throw core::ConfigError(o.scene, 0, "", "expected --labels, --unit and --up-axis only with a mesh file");
  }
  if (mesh) {
    spec.mesh.labels_path = o.labels;
    spec.mesh.unit_scale_m = scenes::metres_per_unit(o.unit);
    if (spec.mesh.unit_scale_m == 0.0) {
      throw core::ConfigError("--unit", 0, "", "expected one of m, dm, cm, mm, in, ft, got '" + o.unit + "'");
    }
    if (o.up_axis != "z" && o.up_axis != "y") {
      throw core::ConfigError("--up-axis", 0, "", "expected z or y, got '" + o.up_axis + "'");
    }
    spec.mesh.up_axis = o.up_axis == "y" ? scenes::UpAxis::kY : scenes::UpAxis::kZ;
  }
  return spec;
}

scenes::Scene build(const SceneOptions& o) {
  std::vector<std::string> warnings;
  scenes::Scene scene = scenes::build_scene(spec_of(o), &warnings);
  for (const auto& w : warnings) std::cerr << "granary: warning: " << w << "\n";
  return scene;
}

int generate(const SceneOptions& o) {
  const scenes::Scene scene = build(o);
  const auto written = scenes::write_scene_mesh(scene, o.out);
  std::cout << "wrote";
  for (const auto& w : written) std::cout << " " << w;
  std::cout << " (" << scene.num_faces() << " triangles, " << scene.planes().size() << " planes)\n";
  return kExitOk;
}

int info(const SceneOptions& o) {
  const scenes::SceneSpec spec = spec_of(o);
  scenes::MeshDiagnostics d;
  std::vector<std::string> warnings;
  scenes::Scene scene;
  if (spec.kind == scenes::SceneSpec::Kind::kMeshFile) {
    scenes::LoadedMesh loaded = scenes::load_mesh_file(spec.mesh);
    d = loaded.diagnostics;
    scene = std::move(loaded.scene);
  } else {
    scene = scenes::build_scene(spec);
    d = scenes::check_scene(scene);
  }
  const Eigen::AlignedBox3d box = scene.bounds();
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "scene:        " << spec.describe() << "\n"
            << "triangles:    " << scene.num_faces() << " (file faces " << d.faces << ", vertices " << d.vertices
            << ")\n"
            << "bounding box: [" << box.min().transpose() << "] .. [" << box.max().transpose() << "] m\n"
            << "size:         " << box.sizes().transpose() << " m\n"
            << "planes:       " << scene.planes().size() << "\n"
            << "labels:       " << d.label_source << "\n"
            << "area per class (m^2):\n";
  std::cout << std::setprecision(1);
  for (const auto& [c, area] : scenes::area_per_class(scene)) {
    std::cout << "  " << std::left << std::setw(11) << scenes::to_string(c) << std::right << std::setw(12) << area
              << "\n";
  }
  const bool loaded = spec.kind == scenes::SceneSpec::Kind::kMeshFile;
  const char* fate = loaded ? " (removed)" : "";
  std::cout << "problems:\n"
            << "  NaN vertices:       " << d.nan_vertices
            << (d.nan_faces ? " (" + std::to_string(d.nan_faces) + " faces removed)" : "") << "\n"
            << "  degenerate faces:   " << d.degenerate_faces << fate << "\n"
            << "  duplicate faces:    " << d.duplicate_faces << fate << "\n"
            << "  open edges:         " << d.open_edges << "\n"
            << "  plane ids dropped:  " << d.dropped_planes << "\n";
  return kExitOk;
}

int render(const SceneOptions& o) {
  sim::RenderSettings settings;
  if (o.view == "top")
    settings.view = sim::View::kTop;
  else if (o.view == "side")
    settings.view = sim::View::kSide;
  else if (o.view == "iso")
    settings.view = sim::View::kIso;
  else
    throw core::ConfigError("--view", 0, "", "expected top, side or iso, got '" + o.view + "'");
  if (o.width_px < 16 || o.width_px > 8192 || o.height_px < 16 || o.height_px > 8192) {
    throw core::ConfigError("--size", 0, "", "expected a width and height in [16, 8192] pixels");
  }
  settings.width_px = o.width_px;
  settings.height_px = o.height_px;
  const scenes::Scene scene = build(o);
  core::write_png(o.out, sim::render_scene(scene, settings));
  std::cout << "wrote " << o.out << " (" << o.width_px << " x " << o.height_px << ", " << o.view << " view)\n";
  return kExitOk;
}

void add_mesh_options(CLI::App* cmd, SceneOptions& o) {
  cmd->add_option("--labels", o.labels, "label file of a mesh (docs/scenes.md)");
  cmd->add_option("--unit", o.unit, "unit of a mesh file: m, dm, cm, mm, in, ft")->capture_default_str();
  cmd->add_option("--up-axis", o.up_axis, "up axis of a mesh file: z, or y (modelling tools)")->capture_default_str();
}

}  // namespace

Command add_scene_command(CLI::App& app) {
  auto options = std::make_shared<SceneOptions>();
  auto chosen = std::make_shared<std::function<int()>>();
  CLI::App* cmd = app.add_subcommand("scene", "scenes: generate a preset's mesh, inspect a mesh, render a view");
  cmd->require_subcommand(1);

  CLI::App* gen = cmd->add_subcommand("generate", "write a preset or SCENE.yaml as a mesh with its labels");
  gen->add_option("scene", options->scene, "preset name or SCENE.yaml")->required();
  gen->add_option("-o,--out", options->out, "output mesh, .ply or .obj (labels go to OUT.labels)")->required();
  gen->callback([options, chosen] { *chosen = [options] { return generate(*options); }; });

  CLI::App* inf = cmd->add_subcommand("info", "triangles, bounding box, area per class and faults of a mesh");
  inf->add_option("mesh", options->scene, "mesh file (OBJ, PLY, STL, OFF), preset name or SCENE.yaml")->required();
  add_mesh_options(inf, *options);
  inf->callback([options, chosen] { *chosen = [options] { return info(*options); }; });

  CLI::App* ren = cmd->add_subcommand("render", "draw a scene through the Embree ray caster into a PNG");
  ren->add_option("scene", options->scene, "preset name, SCENE.yaml or mesh file")->required();
  ren->add_option("-o,--out", options->out, "output PNG")->required();
  ren->add_option("--view", options->view, "top, side or iso")->capture_default_str();
  ren->add_option("--width", options->width_px, "image width in pixels")->capture_default_str();
  ren->add_option("--height", options->height_px, "image height in pixels")->capture_default_str();
  add_mesh_options(ren, *options);
  ren->callback([options, chosen] { *chosen = [options] { return render(*options); }; });

  return {cmd, [chosen] { return (*chosen)(); }};
}

}  // namespace granary::apps
