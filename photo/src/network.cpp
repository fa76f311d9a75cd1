#include "granary/photo/network.hpp"

#include <algorithm>
#include <cmath>

#include "granary/core/config_error.hpp"
#include "granary/core/random.hpp"
#include "granary/core/units.hpp"

namespace granary::photo {
namespace {

// R_world_camera of a camera at CENTRE looking at TARGET, rolled by ROLL about its axis; image
// rows run downwards along world -z (or along world -y when looking straight down).
Eigen::Isometry3d look_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& target, double roll_rad) {
  const Eigen::Vector3d z = (target - centre).normalized();
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  if (std::abs(z.dot(down)) > 0.99) down = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = down.cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R << x, y, z;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = centre;
  return T;
}

std::vector<Eigen::Isometry3d> arc_poses(const NetworkSettings& s) {
  // Convergent images on the target's north side, rolled by quarter turns in turn so that the
  // principal point separates from the attitude (the usual self-calibration network).
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < s.image_count; ++i) {
    const double f = s.image_count > 1 ? static_cast<double>(i) / (s.image_count - 1) : 0.5;
    const double azimuth = (30.0 + 120.0 * f) * core::kPi / 180.0;
    const double d = s.distance_min_m + (s.distance_max_m - s.distance_min_m) * ((i % 3) / 2.0);
    const double h = (i % 2 == 0) ? 1.0 : 2.2;
    const Eigen::Vector3d centre = s.target_m + Eigen::Vector3d(d * std::cos(azimuth), d * std::sin(azimuth), h);
    poses.push_back(look_at(centre, s.target_m, (i % 4 == 1 ? 0.5 : 0.0) * core::kPi));
  }
  return poses;
}

std::vector<Eigen::Isometry3d> grid_poses(const NetworkSettings& s) {
  // A block of strips over the grain, 40 x 18 m about the hall's centre, looking nearly straight
  // down and turned by quarter turns image by image.
  const double length_m = 40.0, width_m = 18.0;
  const int columns = std::max(1, static_cast<int>(std::lround(std::sqrt(s.image_count * length_m / width_m))));
  const int rows = (s.image_count + columns - 1) / columns;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < s.image_count; ++i) {
    const int r = i / columns, c = i % columns;
    const double x = columns > 1 ? -length_m / 2 + length_m * c / (columns - 1) : 0.0;
    const double y = rows > 1 ? -width_m / 2 + width_m * r / (rows - 1) : 0.0;
    const double h = s.distance_min_m + (s.distance_max_m - s.distance_min_m) * ((i % 2) ? 1.0 : 0.0);
    const Eigen::Vector3d centre(x, y, h);
    const Eigen::Vector3d target(x + 0.6 * std::cos(i * 2.1), y + 0.6 * std::sin(i * 2.1), 0.0);
    poses.push_back(look_at(centre, target, 0.5 * core::kPi * (i % 4)));
  }
  return poses;
}

Eigen::Vector3d first_tangent(const Eigen::Vector3d& n) {
  const Eigen::Vector3d e = std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return n.cross(e).normalized();
}

struct Sampler {
  const Network& net;
  const sim::RayCaster& caster;
  const scenes::Scene& scene;

  sim::RayHit cast(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    sim::Ray ray;
    ray.origin = from.cast<float>();
    ray.direction = (to - from).normalized().cast<float>();
    return caster.cast(ray);
  }
  // X is the first surface seen from image I's centre, within the frame and the incidence limit.
  bool sees(int image, const Eigen::Vector3d& x, const Eigen::Vector3d& normal, Eigen::Vector2d* pixel) const {
    const Eigen::Vector3d c = net.T_world_camera[image].translation();
    if (!true_pixel(net, image, x, pixel)) return false;
    const double margin = 10.0;
    if (pixel->x() < margin || pixel->y() < margin || pixel->x() > net.camera.width_px - margin ||
        pixel->y() > net.camera.height_px - margin)
      return false;
    const Eigen::Vector3d d = (x - c).normalized();
    if (std::acos(std::min(1.0, std::abs(d.dot(normal)))) > net.settings.incidence_limit_deg * core::kPi / 180.0)
      return false;
    const sim::RayHit hit = cast(c, x);
    return hit.hit && std::abs(hit.range_m - (x - c).norm()) < 1e-3;
  }
};

}  // namespace

std::string to_string(NetworkPreset preset) { return preset == NetworkPreset::kUav ? "uav" : "close-range"; }

void NetworkSettings::validate() const {
  auto fail = [](const std::string& field, const std::string& what) {
    throw core::ConfigError("photo", 0, field, what);
  };
  if (image_count < 3 || image_count > 500) fail("network.image_count", "expected an integer in [3, 500]");
  if (!(distance_min_m > 0.0) || !(distance_max_m >= distance_min_m))
    fail("network.distance_m", "expected 0 < min <= max metres");
  if (!(max_range_m > 0.0)) fail("network.max_range_m", "expected a positive distance in metres");
  if (tie_point_count < 10) fail("tie_points.count", "expected at least 10");
  if (check_point_count < 0) fail("check_points.count", "expected a count >= 0");
  if (!(steep_fraction >= 0.0 && steep_fraction <= 0.9)) fail("tie_points.steep_fraction", "expected [0, 0.9]");
  if (min_images < 2) fail("tie_points.min_images", "expected at least 2");
  if (!(incidence_limit_deg > 0.0 && incidence_limit_deg < 90.0))
    fail("tie_points.incidence_limit_deg", "expected degrees in (0, 90)");
  if (!(pixel_noise_px >= 0.0)) fail("tie_points.pixel_noise_px", "expected a sigma >= 0");
  if (!(gross_fraction >= 0.0 && gross_fraction < 0.5)) fail("tie_points.gross_fraction", "expected [0, 0.5)");
  if (!(gross_shift_px >= 0.0)) fail("tie_points.gross_shift_px", "expected pixels >= 0");
}

NetworkSettings preset_settings(NetworkPreset preset) {
  NetworkSettings s;
  s.preset = preset;
  if (preset == NetworkPreset::kUav) {
    // 37 images (Table 1) under the roof at the height that gives a 2.5 cm GSD on the grain: a
    // DJI 1-inch sensor (13.2 x 8.8 mm) read out at 640 x 427 pixels behind a 5.4 mm lens.
    s.image_count = 37;
    s.distance_min_m = 6.3;
    s.distance_max_m = 6.7;
    s.target_m = Eigen::Vector3d::Zero();
    s.camera.width_px = 640;
    s.camera.height_px = 427;
    s.camera.pixel_pitch_m = 13.2e-3 / 640;
    s.camera.principal_distance_m = 5.4e-3;
    s.incidence_limit_deg = 75.0;
    s.max_range_m = 15.0;
    s.steep_fraction = 0.3;
    s.tie_plane_offset_gsd = 12.0;  // 0.3 m: the equipment's faces are 2-3 m wide
  }
  // The true camera is not the nominal one the coarse start assumes (coarse_start.hpp).
  s.camera.x0_m = 12.0 * s.camera.pixel_pitch_m;
  s.camera.y0_m = -8.0 * s.camera.pixel_pitch_m;
  s.camera.principal_distance_m *= 1.004;
  s.camera.k1 = -0.08;
  s.camera.k2 = 0.03;
  s.camera.k3 = 0.0;
  s.camera.p1 = 2e-4;
  s.camera.p2 = -1e-4;
  return s;
}

std::vector<Eigen::Isometry3d> network_poses(const NetworkSettings& settings) {
  return settings.preset == NetworkPreset::kUav ? grid_poses(settings) : arc_poses(settings);
}

bool true_pixel(const Network& network, int image, const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel) {
  const bool front = project_point(network.camera, network.T_world_camera[image], point_m, pixel);
  if (network.settings.truth_k4 == 0.0) return front;
  const Eigen::Vector3d p = network.T_world_camera[image].inverse() * point_m;
  const double x = p.x() / p.z(), y = p.y() / p.z(), r2 = x * x + y * y;
  const double k = network.settings.truth_k4 * r2 * r2 * r2 * r2 * network.camera.principal_distance_px();
  *pixel += Eigen::Vector2d(x * k, y * k);
  return front;
}

namespace {

// A candidate point: the surface seen through a random pixel of one image, on a planar face whose
// patch reaches the tie-plane neighbours.
bool candidate(const Sampler& sampler, std::uint64_t stream, std::uint64_t a, double offset_m, TiePoint* tie) {
  const Network& net = sampler.net;
  const int image = static_cast<int>(a % net.T_world_camera.size());
  const Eigen::Vector2d px(net.camera.width_px * core::uniform01(stream, 2 * a),
                           net.camera.height_px * core::uniform01(stream, 2 * a + 1));
  const Eigen::Isometry3d& T = net.T_world_camera[image];
  const Eigen::Vector3d c = T.translation();
  const Eigen::Vector3d d = T.linear() * ray_in_camera(net.camera, px);
  const sim::RayHit hit = sampler.cast(c, c + d);
  if (!hit.hit || hit.range_m > net.settings.max_range_m || sampler.scene.truth(hit.face).plane_id == scenes::kNoPlane)
    return false;
  const int plane = sampler.scene.truth(hit.face).plane_id;
  tie->truth_m = c + hit.range_m * d;
  tie->normal = hit.normal;
  const Eigen::Vector3d t1 = first_tangent(hit.normal), t2 = hit.normal.cross(t1);
  tie->neighbours_truth_m[0] = tie->truth_m + offset_m * t1;
  tie->neighbours_truth_m[1] = tie->truth_m + offset_m * t2;
  // The patch must be one plane on all four sides, so that the cloud's planes there are exact.
  for (const Eigen::Vector3d& step : {t1, t2, Eigen::Vector3d(-t1), Eigen::Vector3d(-t2)}) {
    const Eigen::Vector3d q = tie->truth_m + 1.5 * offset_m * step;
    const sim::RayHit h = sampler.cast(c, q);
    if (!h.hit || sampler.scene.truth(h.face).plane_id != plane || std::abs(h.range_m - (q - c).norm()) > 1e-4)
      return false;
  }
  return true;
}

// The images that see the point and both neighbours; their true pixels.
void observe(const Sampler& sampler, TiePoint* tie) {
  for (int j = 0; j < static_cast<int>(sampler.net.T_world_camera.size()); ++j) {
    Observation o;
    o.image = j;
    if (sampler.sees(j, tie->truth_m, tie->normal, &o.pixel) &&
        sampler.sees(j, tie->neighbours_truth_m[0], tie->normal, &o.neighbours[0]) &&
        sampler.sees(j, tie->neighbours_truth_m[1], tie->normal, &o.neighbours[1]))
      tie->observations.push_back(o);
  }
}

void add_noise(const NetworkSettings& s, std::uint64_t noise, std::uint64_t gross, std::uint64_t serial,
               bool may_be_gross, TiePoint* tie) {
  std::uint64_t k = serial * 4096;
  for (Observation& o : tie->observations) {
    for (Eigen::Vector2d* p : {&o.pixel, &o.neighbours[0], &o.neighbours[1]}) {
      p->x() += s.pixel_noise_px * core::standard_normal(noise, k++);
      p->y() += s.pixel_noise_px * core::standard_normal(noise, k++);
    }
  }
  if (!may_be_gross || core::uniform01(gross, 3 * serial) >= s.gross_fraction) return;
  // A mismatch: in one image the point and its neighbours were matched GROSS_SHIFT_PX away.
  tie->gross = true;
  const auto which = static_cast<std::size_t>(core::uniform01(gross, 3 * serial + 1) * tie->observations.size());
  const double angle = 2.0 * core::kPi * core::uniform01(gross, 3 * serial + 2);
  const Eigen::Vector2d shift = s.gross_shift_px * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  Observation& o = tie->observations[std::min(which, tie->observations.size() - 1)];
  o.pixel += shift;
  o.neighbours[0] += shift;
  o.neighbours[1] += shift;
}

}  // namespace

Network simulate_network(const NetworkSettings& settings, const sim::RayCaster& caster, const scenes::Scene& scene) {
  settings.validate();
  Network net;
  net.settings = settings;
  net.camera = settings.camera;
  net.T_world_camera = network_poses(settings);
  net.gsd_m = settings.camera.gsd_m(0.5 * (settings.distance_min_m + settings.distance_max_m));
  const Sampler sampler{net, caster, scene};
  const std::uint64_t pick = core::derive_seed(settings.seed, core::stream_id("photo.pick"));
  const std::uint64_t noise = core::derive_seed(settings.seed, core::stream_id("photo.pixel_noise"));
  const std::uint64_t gross = core::derive_seed(settings.seed, core::stream_id("photo.gross"));
  const std::size_t ties = settings.tie_point_count, checks = settings.check_point_count;
  const double offset_m = settings.tie_plane_offset_gsd * net.gsd_m;
  std::uint64_t serial = 0;
  std::size_t level_count = 0;
  const auto level_quota = static_cast<std::size_t>(std::ceil((1.0 - settings.steep_fraction) * (ties + checks)));
  for (std::uint64_t a = 0; a < 200 * (ties + checks); ++a) {
    if (net.tie_points.size() >= ties && net.check_points.size() >= checks) break;
    TiePoint tie;
    if (!candidate(sampler, pick, a, offset_m, &tie)) continue;
    const bool steep = std::abs(tie.normal.z()) < std::sqrt(0.5);
    if (!steep && level_count >= level_quota) continue;
    observe(sampler, &tie);
    if (static_cast<int>(tie.observations.size()) < settings.min_images) continue;
    // Every fourth point is a check point until there are enough of them.
    const bool check = net.check_points.size() < checks && (serial % 4 == 3 || net.tie_points.size() >= ties);
    if (!check && net.tie_points.size() >= ties) continue;
    add_noise(settings, noise, gross, serial++, !check, &tie);
    level_count += !steep;
    (check ? net.check_points : net.tie_points).push_back(std::move(tie));
  }
  return net;
}

}  // namespace granary::photo
