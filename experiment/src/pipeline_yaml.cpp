#include "pipeline_yaml.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "granary/core/config_error.hpp"
#include "granary/core/pose.hpp"
#include "granary/core/yaml_text.hpp"
#include "granary/experiment/pipeline_config.hpp"

namespace granary::experiment {
namespace detail {
namespace {

// The native engine's fields (registration.native: docs/registration.md).
void read_native(core::MapReader& r, registration::NativeSettings& s) {
  const std::string kernel = r.text("kernel", registration::to_string(s.kernel));
  if (kernel == "none")
    s.kernel = registration::RobustKernel::kNone;
  else if (kernel == "huber")
    s.kernel = registration::RobustKernel::kHuber;
  else if (kernel == "cauchy")
    s.kernel = registration::RobustKernel::kCauchy;
  else
    r.fail("kernel", "expected none, huber or cauchy, got '" + kernel + "'");
  s.kernel_width = r.positive("kernel_width", s.kernel_width, 100.0);
  const std::string neighbourhood = r.text("neighbourhood", registration::to_string(s.neighbourhood));
  if (neighbourhood == "k")
    s.neighbourhood = registration::CovarianceNeighbourhood::kNearestK;
  else if (neighbourhood == "radius")
    s.neighbourhood = registration::CovarianceNeighbourhood::kRadius;
  else if (neighbourhood == "spanning")
    s.neighbourhood = registration::CovarianceNeighbourhood::kSpanning;
  else
    r.fail("neighbourhood", "expected k, radius or spanning, got '" + neighbourhood + "'");
  s.covariance_radius_m = r.positive("covariance_radius_m", s.covariance_radius_m, 10.0);
  s.covariance_min_span_m = r.positive("covariance_min_span_m", s.covariance_min_span_m, 10.0);
  s.covariance_max_k = r.integer("covariance_max_k", s.covariance_max_k, 3, 1000);
  s.plane_epsilon = r.positive("plane_epsilon", s.plane_epsilon);
  s.covariance_k = r.integer("covariance_k", s.covariance_k, 0, 1000);
  s.max_normal_ambiguity = r.positive("max_normal_ambiguity", s.max_normal_ambiguity);
  s.reciprocal = r.boolean("reciprocal", s.reciprocal);
  core::validated(r, [&] { s.validate(); });
}

// The verdict's fields (registration.convergence: docs/metrics.md#convergence-verdict).
void read_convergence(core::MapReader& r, registration::ConvergenceSettings& s) {
  s.prior_rotation_sigma_rad =
      core::deg_to_rad(r.non_negative("prior_rotation_sigma_deg", core::rad_to_deg(s.prior_rotation_sigma_rad)));
  s.prior_translation_sigma_m = r.non_negative("prior_translation_sigma_m", s.prior_translation_sigma_m);
  s.max_prior_chi2 = r.positive("max_prior_chi2", s.max_prior_chi2);
  s.plane_inlier_distance_m = r.positive("plane_inlier_distance_m", s.plane_inlier_distance_m);
  s.min_plane_inlier_ratio = r.non_negative("min_plane_inlier_ratio", s.min_plane_inlier_ratio);
  s.max_refine_rotation_rad =
      core::deg_to_rad(r.positive("max_refine_rotation_deg", core::rad_to_deg(s.max_refine_rotation_rad)));
  s.max_refine_translation_m = r.positive("max_refine_translation_m", s.max_refine_translation_m);
  core::validated(r, [&] { s.validate(); });
}

void read_registration(core::MapReader& r, registration::RegistrationSettings& s) {
  s.max_correspondence_distance_m = r.positive("max_correspondence_distance_m", s.max_correspondence_distance_m, 100.0);
  s.max_iterations = r.integer("max_iterations", s.max_iterations, 1, 10000);
  s.transformation_epsilon = r.non_negative("transformation_epsilon", s.transformation_epsilon);
  s.euclidean_fitness_epsilon = r.non_negative("euclidean_fitness_epsilon", s.euclidean_fitness_epsilon);
  s.reciprocal_correspondences = r.boolean("reciprocal_correspondences", s.reciprocal_correspondences);
  s.normal_k = r.integer("normal_k", s.normal_k, 3, 1000);
  s.gicp_covariance_k = r.integer("gicp_covariance_k", s.gicp_covariance_k, 3, 1000);
  s.ndt_resolution_m = r.positive("ndt_resolution_m", s.ndt_resolution_m, 100.0);
  s.ndt_step_size_m = r.positive("ndt_step_size_m", s.ndt_step_size_m, 10.0);
  s.min_inlier_ratio = r.non_negative("min_inlier_ratio", s.min_inlier_ratio);
  core::MapReader native = core::child_map(r, "native");
  read_native(native, s.native);
  native.reject_unknown();
  core::MapReader convergence = core::child_map(r, "convergence");
  read_convergence(convergence, s.convergence);
  convergence.reject_unknown();
  core::validated(r, [&] { s.validate(); });
}

void read_footprint(core::MapReader& r, registration::FootprintSettings& s) {
  s.azimuth_bin_rad = core::deg_to_rad(r.number("azimuth_bin_deg", core::rad_to_deg(s.azimuth_bin_rad), 0.01, 90.0,
                                                "a bin of 0.01 to 90 degrees (docs/limits.md)"));
  s.angular_margin_rad = core::deg_to_rad(r.non_negative("angular_margin_deg", core::rad_to_deg(s.angular_margin_rad)));
  s.range_margin_m = r.non_negative("range_margin_m", s.range_margin_m);
  core::validated(r, [&] { s.validate(); });
}

registration::Method read_method(core::MapReader& r, const YAML::Node& n, const std::string& field) {
  std::string names;
  for (auto m : registration::all_methods()) names += (names.empty() ? "" : ", ") + registration::to_string(m);
  const auto m = n.IsScalar() ? registration::method_from_string(n.Scalar()) : std::nullopt;
  if (!m) r.fail_at(n, field, "expected one of " + names + ", got '" + (n.IsScalar() ? n.Scalar() : "?") + "'");
  return *m;
}

}  // namespace

void read_pipeline(core::MapReader& r, registration::PipelineSettings& p, registration::Method& primary) {
  p.reference = r.text("reference", p.reference);
  if (p.reference.empty()) r.fail("reference", "expected auto, by-density or a sensor name");
  if (r.has("methods")) {
    const YAML::Node list = r.node("methods");
    if (!list.IsSequence() || list.size() == 0) r.fail("methods", "expected a non-empty list of methods");
    p.methods.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto m = read_method(r, list[i], r.field("methods") + "[" + std::to_string(i) + "]");
      for (auto seen : p.methods) {
        if (seen == m) r.fail("methods", "expected each method once, got '" + registration::to_string(m) + "' twice");
      }
      p.methods.push_back(m);
    }
  } else {
    r.node("methods");
  }
  if (r.has("primary_method")) {
    primary = read_method(r, r.node("primary_method"), r.field("primary_method"));
  } else {
    r.node("primary_method");
    if (r.has("methods")) primary = p.methods.front();  // a list without its primary: the first listed
  }
  bool primary_listed = false;
  for (auto m : p.methods) primary_listed |= m == primary;
  if (!primary_listed) r.fail("primary_method", "expected one of the methods listed in pipeline.methods");
  p.voxel_leaf_m = r.positive("voxel_leaf_m", p.voxel_leaf_m, 100.0);
  p.min_points = static_cast<std::size_t>(r.integer("min_points", static_cast<int>(p.min_points), 1, 50000000));
  p.min_overlap_ratio = r.non_negative("min_overlap_ratio", p.min_overlap_ratio);
  if (r.has("crop_boxes")) {
    core::MapReader boxes = core::child_map(r, "crop_boxes");
    p.crop_boxes_base.clear();
    for (const auto& kv : r.node("crop_boxes")) {
      const std::string name = kv.first.Scalar();
      core::MapReader b = core::child_map(boxes, name);
      registration::CropBox box;
      box.min_m = b.vec3("min_m", box.min_m);
      box.max_m = b.vec3("max_m", box.max_m);
      if (!(box.min_m.array() < box.max_m.array()).all()) b.fail("max_m", "expected max_m > min_m on every axis");
      b.reject_unknown();
      p.crop_boxes_base[name] = box;
    }
  } else {
    r.node("crop_boxes");
  }
  // Without an explicit mode: the boxes when there are any, the automatic region otherwise.
  const std::string crop = r.text("crop", p.crop_boxes_base.empty() ? "auto" : "boxes");
  if (crop == "boxes")
    p.crop = registration::CropMode::kBoxes;
  else if (crop == "auto")
    p.crop = registration::CropMode::kAuto;
  else if (crop == "none")
    p.crop = registration::CropMode::kNone;
  else
    r.fail("crop", "expected boxes, auto or none, got '" + crop + "'");
  if (p.crop == registration::CropMode::kBoxes && p.crop_boxes_base.empty()) {
    r.fail("crop", "expected crop_boxes for crop: boxes (or crop: auto)");
  }
  core::MapReader overlap = core::child_map(r, "overlap");
  read_footprint(overlap, p.footprint);
  overlap.reject_unknown();
  core::MapReader reg = core::child_map(r, "registration");
  read_registration(reg, p.registration);
  reg.reject_unknown();
  core::validated(r, [&] { p.validate(); });
}

std::optional<UnknownName> unknown_sensor_name(const registration::PipelineSettings& p,
                                               const std::vector<std::string>& names, const std::string& kind) {
  const auto known = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (p.reference != registration::kReferenceAuto && p.reference != registration::kReferenceByDensity &&
      !known(p.reference)) {
    return UnknownName{
        "reference", "expected auto, by-density or one of the " + kind + "s (" + list + "), got '" + p.reference + "'"};
  }
  for (const auto& [name, box] : p.crop_boxes_base) {
    if (!known(name)) {
      return UnknownName{"crop_boxes", "expected boxes keyed by " + kind + " names (" + list + "), got '" + name + "'"};
    }
  }
  return std::nullopt;
}

void check_pipeline_sensors(core::MapReader& r, const registration::PipelineSettings& p,
                            const std::vector<std::string>& names) {
  if (const auto e = unknown_sensor_name(p, names, "sensor")) r.fail(e->field, e->expected);
}

}  // namespace detail

PipelineConfig default_pipeline_config() {
  PipelineConfig c;
  c.settings.reference = registration::kReferenceAuto;
  c.settings.crop = registration::CropMode::kAuto;
  return c;
}

PipelineConfig parse_pipeline_config(const std::string& yaml_text, const std::string& source_name) {
  PipelineConfig c = default_pipeline_config();
  c.source = source_name;
  const YAML::Node root = core::parse_yaml(yaml_text, source_name);
  if (!root || root.IsNull()) return c;
  if (!root.IsMap()) throw core::ConfigError(source_name, 0, "", "expected a YAML map of pipeline fields");
  try {
    core::MapReader r(source_name, root, "");
    detail::read_pipeline(r, c.settings, c.primary_method);
    r.reject_unknown();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                            "unexpected YAML structure: " + e.msg);
  }
  return c;
}

PipelineConfig load_pipeline_config(const std::string& path) {
  return parse_pipeline_config(core::read_text_file(path, "pipeline file"), path);
}

}  // namespace granary::experiment
