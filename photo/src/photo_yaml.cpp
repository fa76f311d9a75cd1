#include "granary/photo/photo_yaml.hpp"

#include <cmath>
#include <filesystem>

#include "granary/core/config_reader.hpp"
#include "granary/core/extrinsics.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/yaml_text.hpp"
#include "granary/scenes/scene_spec.hpp"

namespace granary::photo {
namespace {

void read_network(core::MapReader& top, NetworkSettings* n) {
  core::MapReader r = core::child_map(top, "network");
  n->image_count = r.integer("image_count", n->image_count, 3, 500);
  if (r.has("distance_m")) {
    const std::vector<double> d = r.numbers("distance_m", 2);
    if (!(d[0] > 0.0 && d[1] >= d[0])) r.fail("distance_m", "expected [min, max] metres with 0 < min <= max");
    n->distance_min_m = d[0];
    n->distance_max_m = d[1];
  }
  n->max_range_m = r.positive("max_range_m", n->max_range_m);
  n->truth_k4 = r.number("truth_k4", n->truth_k4, -1.0, 1.0, "an r^8 coefficient in [-1, 1]");
  r.reject_unknown();
}

void read_tie_points(core::MapReader& top, NetworkSettings* n) {
  core::MapReader r = core::child_map(top, "tie_points");
  n->tie_point_count = r.integer("count", n->tie_point_count, 10, 100000);
  n->check_point_count = r.integer("check_points", n->check_point_count, 0, 100000);
  n->min_images = r.integer("min_images", n->min_images, 2, 100);
  n->incidence_limit_deg = r.number("incidence_limit_deg", n->incidence_limit_deg, 1.0, 89.0, "degrees in [1, 89]");
  n->pixel_noise_px = r.non_negative("pixel_noise_px", n->pixel_noise_px);
  n->gross_fraction = r.number("gross_fraction", n->gross_fraction, 0.0, 0.49, "a fraction in [0, 0.49]");
  n->gross_shift_px = r.non_negative("gross_shift_px", n->gross_shift_px);
  n->steep_fraction = r.number("steep_fraction", n->steep_fraction, 0.0, 0.9, "a fraction in [0, 0.9]");
  r.reject_unknown();
}

void read_coarse(core::MapReader& top, CoarseSettings* c) {
  core::MapReader r = core::child_map(top, "coarse");
  c->datum_position_sigma_m = r.non_negative("datum_position_sigma_m", c->datum_position_sigma_m);
  c->datum_attitude_sigma_deg = r.non_negative("datum_attitude_sigma_deg", c->datum_attitude_sigma_deg);
  c->position_sigma_m = r.positive("position_sigma_m", c->position_sigma_m);
  c->attitude_sigma_deg = r.positive("attitude_sigma_deg", c->attitude_sigma_deg);
  r.reject_unknown();
}

void read_fine(core::MapReader& top, FineSettings* f) {
  core::MapReader r = core::child_map(top, "fine");
  f->normal_limit_deg = r.number("normal_limit_deg", f->normal_limit_deg, 0.1, 89.0, "degrees in [0.1, 89]");
  f->max_rounds = r.integer("max_rounds", f->max_rounds, 1, 1000);
  f->correction_rmse_stop = r.positive("correction_rmse_stop", f->correction_rmse_stop);
  f->threads = r.integer("threads", f->threads, 1, 256);
  r.reject_unknown();
}

// [[x, y, z, yaw_deg], ...]: the robot base's origin in the world and its heading.
std::vector<Eigen::Isometry3d> read_stations(core::MapReader& r) {
  const YAML::Node list = r.node("stations");
  if (!list.IsSequence() || list.size() == 0 || list.size() > 100)
    r.fail("stations", "expected a list of 1 to 100 stations [x, y, z, yaw_deg] (metres, degrees)");
  std::vector<Eigen::Isometry3d> stations;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string field = r.field("stations") + "[" + std::to_string(i) + "]";
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    bool ok = item.IsSequence() && item.size() == 4;
    for (std::size_t k = 0; ok && k < 4; ++k) {
      ok = item[k].IsScalar() && YAML::convert<double>::decode(item[k], v[k]) && std::isfinite(v[k]) &&
           std::abs(v[k]) <= (k < 3 ? 1e6 : 360.0);
    }
    if (!ok) r.fail_at(item, field, "expected [x, y, z, yaw_deg]: metres within 1e6, degrees within 360");
    stations.push_back(core::make_pose({v[0], v[1], v[2]}, {0.0, 0.0, v[3] * core::kPi / 180.0}));
  }
  return stations;
}

void read_reference(core::MapReader& top, const std::string& base_dir, const RigLoader& load_rig,
                    PhotoExperiment* e) {
  core::MapReader r = core::child_map(top, "reference");
  const std::string kind = r.text("source", to_string(e->reference));
  if (kind != "scanner" && kind != "rig") r.fail("source", "expected scanner or rig, got '" + kind + "'");
  e->reference = kind == "rig" ? ReferenceSource::kRig : ReferenceSource::kScanner;
  const bool rig = e->reference == ReferenceSource::kRig;
  // Each field belongs to one source: a field the run would ignore is refused, not dropped.
  if (rig && r.has("range_noise_m")) r.fail("range_noise_m", "is the scanner's: the rig's sensors carry their own noise");
  if (!rig && r.has("extrinsics")) r.fail("extrinsics", "is the rig's: set source: rig");
  if (!rig && r.has("stations")) r.fail("stations", "is the rig's: set source: rig");
  if (!rig && r.has("rig")) r.fail("rig", "is the rig's: set source: rig");
  if (r.has("rig")) {
    // Read before the extrinsics, which must name every sensor of this rig.
    const std::string path = (std::filesystem::path(base_dir) / r.text("rig", "")).string();
    if (!load_rig) r.fail("rig", "expected no rig file here: this reader takes the default rig only");
    e->rig_reference.rig = load_rig(path);
    e->rig_reference.rig_source = path;
  }
  e->scan.range_noise_m = r.non_negative("range_noise_m", e->scan.range_noise_m);
  if (r.has("stations")) e->rig_reference.T_world_base = read_stations(r);
  const std::string extrinsics = r.text("extrinsics", "truth");
  if (extrinsics != "truth") {
    const std::filesystem::path path = std::filesystem::path(base_dir) / extrinsics;
    e->rig_reference.extrinsics_source = path.string();
    e->rig_reference.merged_with = core::read_extrinsics_yaml(path.string());
    e->rig_reference.validate();
  }
  r.reject_unknown();
}

// A scene given as a relative file path (a scene YAML or a mesh: it has an extension or a
// directory) is read from BASE_DIR, the photo file's directory, as the rig's extrinsics are;
// a preset's name stays a name.
std::string scene_argument(const std::string& value, const std::string& base_dir) {
  const std::filesystem::path path(value);
  if (base_dir.empty() || scenes::preset_yaml(value) || !path.is_relative()) return value;
  if (!path.has_extension() && !path.has_parent_path()) return value;
  return (std::filesystem::path(base_dir) / path).string();
}

}  // namespace

PhotoExperiment photo_experiment_from_yaml(const std::string& yaml_text, const std::string& source,
                                           const RigLoader& load_rig) {
  return photo_experiment_from_yaml(yaml_text, source, std::filesystem::path(source).parent_path().string(), load_rig);
}

PhotoExperiment photo_experiment_from_yaml(const std::string& yaml_text, const std::string& source,
                                           const std::string& base_dir, const RigLoader& load_rig) {
  const YAML::Node root = core::parse_yaml(yaml_text, source);
  core::MapReader top(source, root, "");
  const std::string preset = top.text("preset", "close-range");
  if (preset != "close-range" && preset != "uav")
    top.fail("preset", "expected close-range or uav, got '" + preset + "'");
  const auto seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0));
  PhotoExperiment e = photo_experiment(preset == "uav" ? NetworkPreset::kUav : NetworkPreset::kCloseRange, seed);
  if (top.has("scene")) e.scene = scene_argument(top.text("scene", e.scene), base_dir);
  read_network(top, &e.network);
  read_tie_points(top, &e.network);
  read_reference(top, base_dir, load_rig, &e);
  derive_settings(&e);  // the coarse and fine settings follow the network's; the file's own go on top
  read_coarse(top, &e.coarse);
  read_fine(top, &e.fine);
  top.reject_unknown();
  return e;
}

PhotoExperiment load_photo_experiment(const std::string& path, const RigLoader& load_rig) {
  return photo_experiment_from_yaml(core::read_text_file(path, "photo experiment"), path, load_rig);
}

}  // namespace granary::photo
