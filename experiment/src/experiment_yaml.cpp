#include <filesystem>
#include <fstream>
#include <sstream>

#include "granary/core/cloud_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/core/config_reader.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/yaml_text.hpp"
#include "granary/experiment/experiment.hpp"
#include "granary/core/extrinsics.hpp"
#include "granary/scenes/scene_yaml.hpp"
#include "granary/sim/lidar_catalogue.hpp"
#include "pipeline_yaml.hpp"

namespace granary::experiment {
namespace {

// `max_abs_m` bounds each coordinate of xyz_m (docs/limits.md): PCL's k-d trees abort on clouds
// moved beyond any real scene.
Eigen::Isometry3d read_pose(core::MapReader& r, const Eigen::Isometry3d& fallback, double max_abs_m) {
  const Eigen::Vector3d rpy_rad = core::rpy_of(fallback.linear());
  const Eigen::Vector3d xyz = r.vec3("xyz_m", fallback.translation());
  if (xyz.cwiseAbs().maxCoeff() > max_abs_m) {
    r.fail("xyz_m",
           "expected coordinates within " + std::to_string(static_cast<long long>(max_abs_m)) + " m (docs/limits.md)");
  }
  const Eigen::Vector3d rpy_deg = r.vec3("rpy_deg", rpy_rad * (180.0 / core::kPi));
  return core::make_pose(xyz, rpy_deg * (core::kPi / 180.0));
}

// A catalogue name or a model file / pattern CSV path (relative to the experiment file), then
// the sensor's own overrides of the model (physics: {...}, integration_time_s, columns).
sim::SensorMount read_sensor(core::MapReader& r) {
  sim::SensorMount s;
  s.name = r.text("name", "");
  if (s.name.empty()) r.fail("name", "expected a sensor name");
  const YAML::Node model_node = r.node("model");
  const std::string model = r.text("model", "");
  const std::string base_dir =
      r.file().empty() || r.file()[0] == '<' ? "." : std::filesystem::path(r.file()).parent_path().string();
  const int line = model_node && model_node.Mark().line >= 0 ? model_node.Mark().line + 1 : 0;
  s.model = sim::resolve_lidar_model(model, base_dir.empty() ? "." : base_dir, r.file(), line, r.field("model"));
  YAML::Node overrides(YAML::NodeType::Map);
  for (const char* key : {"integration_time_s", "columns"}) {
    if (r.has(key)) overrides[key] = r.node(key);
  }
  if (r.has("physics")) {
    const YAML::Node physics = r.node("physics");
    if (!physics.IsMap()) r.fail("physics", "expected a map of physics fields (docs/sensors.md)");
    sim::apply_lidar_overrides(s.model, physics, r.file(), r.field("physics"));
  }
  if (overrides.size() > 0) sim::apply_lidar_overrides(s.model, overrides, r.file(), r.field("model"));
  s.model.physics.range_noise_sigma_m = r.non_negative("range_noise_sigma_m", s.model.physics.range_noise_sigma_m);
  s.T_base_sensor = read_pose(r, Eigen::Isometry3d::Identity(), core::kMaxSensorOffsetM);
  if (r.has("azimuth_window_deg")) {
    const Eigen::Vector2d w = r.vec2("azimuth_window_deg", {-180.0, 180.0});
    if (!(w.y() > w.x()) || w.y() - w.x() > 360.0) {
      r.fail("azimuth_window_deg", "expected [min, max] with min < max and at most 360 deg apart");
    }
    s.window = {core::deg_to_rad(w.x()), core::deg_to_rad(w.y())};
  } else {
    r.node("azimuth_window_deg");
  }
  core::validated(r, [&] { s.model.validate(); });
  return s;
}

// evaluation.success_*: the truth thresholds of a result's `success`.
void read_success(core::MapReader& evaluation, SuccessThresholds& s) {
  s.max_rotation_rad =
      core::deg_to_rad(evaluation.positive("success_rotation_deg", core::rad_to_deg(s.max_rotation_rad)));
  s.max_translation_m = evaluation.positive("success_translation_m", s.max_translation_m);
}

// Where a scene's relative mesh paths start: the experiment file's directory, or none when SOURCE
// is a label ("<built-in default>", a sweep cell's name). A label may be of any length, and asked
// without an error code the file system throws for a name it cannot hold.
std::string scene_directory(const std::string& source) {
  std::error_code no_file;
  if (!std::filesystem::is_regular_file(source, no_file)) return "";
  return std::filesystem::path(source).parent_path().string();
}

// granary run judges each correction against the initial error it draws and asks of it what
// success asks (experiment_runner.cpp): a prior or a tolerance written into an experiment would
// be replaced without a word, so it is refused. `granary register`'s pipeline file keeps them.
void refuse_run_owned_convergence(const YAML::Node& root, const std::string& source) {
  // A missing key is an invalid node, which only its bool may be asked.
  if (!root.IsMap()) return;
  const YAML::Node pipeline = root["pipeline"];
  if (!pipeline || !pipeline.IsMap()) return;
  const YAML::Node registration = pipeline["registration"];
  if (!registration || !registration.IsMap()) return;
  const YAML::Node convergence = registration["convergence"];
  if (!convergence || !convergence.IsMap()) return;
  const core::MapReader r(source, convergence, "pipeline.registration.convergence");
  for (const char* key : {"prior_rotation_sigma_deg", "prior_translation_sigma_m"}) {
    if (r.has(key)) r.fail(key, "expected no value in an experiment: granary run sets it from initial_error");
  }
  for (const char* key : {"max_refine_rotation_deg", "max_refine_translation_m"}) {
    if (r.has(key)) r.fail(key, "expected no value in an experiment: granary run sets it from evaluation.success_*");
  }
}

ExperimentConfig parse_document(const YAML::Node& root, const std::string& source) {
  ExperimentConfig c = default_experiment();
  c.source = source;
  if (!root || root.IsNull())
    throw core::ConfigError(source, 0, "", "expected a YAML map of experiment fields, got an empty document");
  core::MapReader top(source, root, "");
  c.name = top.text("name", c.name);
  c.seed = static_cast<std::uint64_t>(top.integer("seed", static_cast<int>(c.seed), 0));

  core::MapReader scene = core::child_map(top, "scene");
  read_scene_block(scene, c.scene, scene_directory(source));

  core::MapReader robot = core::child_map(top, "robot");
  if (c.scene.robot_xyz_m && !robot.has("xyz_m")) c.T_world_base.translation() = *c.scene.robot_xyz_m;
  c.T_world_base = read_pose(robot, c.T_world_base, core::kMaxCoordinateM);
  c.motion.velocity_mps = robot.vec3("velocity_mps", c.motion.velocity_mps);
  c.motion.yaw_rate_radps = core::deg_to_rad(robot.number("yaw_rate_deg_s", core::rad_to_deg(c.motion.yaw_rate_radps)));
  c.deskew = robot.boolean("deskew", c.deskew);
  robot.reject_unknown();

  if (top.has("sensors")) {
    const YAML::Node list = top.node("sensors");
    if (!list.IsSequence() || list.size() < 2) top.fail("sensors", "expected a list of at least two sensors");
    c.rig.sensors.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      core::MapReader s(source, list[i], "sensors[" + std::to_string(i) + "]");
      sim::SensorMount mount = read_sensor(s);
      s.reject_unknown();
      if (c.rig.has(mount.name)) s.fail("name", "expected unique sensor names, got '" + mount.name + "' twice");
      if (mount.name == core::kDefaultBaseFrame) {
        s.fail("name", "expected a name other than the base frame '" + core::kDefaultBaseFrame + "'");
      }
      c.rig.sensors.push_back(mount);
    }
    // The default crop boxes belong to the default rig: a rig of one's own brings its own.
    c.pipeline.crop_boxes_base.clear();
  } else {
    top.node("sensors");
  }

  core::MapReader error = core::child_map(top, "initial_error");
  c.initial_error.rotation_sigma_rad =
      core::deg_to_rad(error.non_negative("rotation_sigma_deg", core::rad_to_deg(c.initial_error.rotation_sigma_rad)));
  c.initial_error.translation_sigma_m = error.non_negative("translation_sigma_m", c.initial_error.translation_sigma_m);
  error.reject_unknown();

  core::MapReader pipeline = core::child_map(top, "pipeline");
  detail::read_pipeline(pipeline, c.pipeline, c.primary_method);
  std::vector<std::string> sensor_names;
  for (const auto& mount : c.rig.sensors) sensor_names.push_back(mount.name);
  detail::check_pipeline_sensors(pipeline, c.pipeline, sensor_names);
  pipeline.reject_unknown();
  refuse_run_owned_convergence(root, source);

  core::MapReader evaluation = core::child_map(top, "evaluation");
  c.point_to_plane.k = evaluation.integer("plane_k", c.point_to_plane.k, 3, 1000);
  c.point_to_plane.max_neighbor_distance_m =
      evaluation.positive("max_neighbor_distance_m", c.point_to_plane.max_neighbor_distance_m, 100.0);
  c.point_to_plane.min_planar_spread = evaluation.non_negative("min_planar_spread", c.point_to_plane.min_planar_spread);
  c.planar_consistency.ransac_distance_m =
      evaluation.positive("plane_ransac_distance_m", c.planar_consistency.ransac_distance_m);
  c.planar_consistency.min_plane_points = static_cast<std::size_t>(
      evaluation.integer("plane_min_points", static_cast<int>(c.planar_consistency.min_plane_points), 3, 10000000));
  c.map_quality.radius_m = evaluation.positive("map_radius_m", c.map_quality.radius_m, 5.0);
  c.map_quality.voxel_leaf_m = evaluation.non_negative("map_voxel_leaf_m", c.map_quality.voxel_leaf_m);
  c.map_quality.max_query_points = static_cast<std::size_t>(
      evaluation.integer("map_max_query_points", static_cast<int>(c.map_quality.max_query_points), 1, 1000000));
  c.accuracy_bound.min_incidence_cos =
      evaluation.non_negative("bound_min_incidence_cos", c.accuracy_bound.min_incidence_cos);
  if (c.accuracy_bound.min_incidence_cos > 1.0) {
    evaluation.fail("bound_min_incidence_cos", "expected a cosine in [0, 1]");
  }
  c.accuracy_bound.degeneracy_ratio = evaluation.positive("degeneracy_ratio", c.accuracy_bound.degeneracy_ratio);
  read_success(evaluation, c.success);
  evaluation.reject_unknown();

  top.reject_unknown();
  return c;
}

}  // namespace

ExperimentConfig default_experiment() {
  ExperimentConfig c;
  c.scene = scenes::preset_scene("warehouse-equipment");
  c.T_world_base = core::make_pose({6.0, -2.0, 0.0}, {0.0, 0.0, 0.0});
  c.rig = sim::default_rig();
  c.pipeline.reference = registration::kReferenceAuto;
  c.pipeline.crop = registration::CropMode::kBoxes;
  // The paper's crop ranges (parameter table), in the base frame: forward pair, rear pair.
  c.pipeline.crop_boxes_base["front"] = {{4.0, -20.0, -1.0}, {20.0, 20.0, 5.0}};
  c.pipeline.crop_boxes_base["rear"] = {{-20.0, 0.0, -1.0}, {-0.5, 20.0, 5.0}};
  return c;
}

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = core::parse_yaml(yaml_text, source_name);
  try {
    return parse_document(root, source_name);
  } catch (const YAML::Exception& e) {  // a shape yaml-cpp itself rejects
    throw core::ConfigError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                            "unexpected YAML structure: " + e.msg);
  }
}

ExperimentConfig load_experiment(const std::string& path) {
  return parse_experiment(core::read_text_file(path, "experiment file"), path);
}

sim::Rig rig_of_experiment_file(const std::string& path) { return load_experiment(path).rig; }

}  // namespace granary::experiment
