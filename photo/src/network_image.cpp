#include "granary/photo/network_image.hpp"

#include <algorithm>
#include <cmath>

namespace granary::photo {
namespace {

void draw_line(core::RgbImage* im, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::uint8_t colour[3]) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
    im->set(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())), colour);
  }
}

void draw_square(core::RgbImage* im, const Eigen::Vector2d& centre, int half, const std::uint8_t colour[3]) {
  const int x = static_cast<int>(std::floor(centre.x())), y = static_cast<int>(std::floor(centre.y()));
  for (int dx = -half; dx <= half; ++dx)
    for (int dy = -half; dy <= half; ++dy) im->set(x + dx, y + dy, colour);
}

}  // namespace

sim::RenderSettings network_view(const Network& net, int width_px) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Isometry3d& T : net.T_world_camera) box.extend(T.translation());
  for (const TiePoint& t : net.tie_points) box.extend(t.truth_m);
  for (const TiePoint& t : net.check_points) box.extend(t.truth_m);
  const double pad_m = 0.1 * box.sizes().head<2>().maxCoeff() + 0.5;
  box.min().head<2>() -= Eigen::Vector2d::Constant(pad_m);
  box.max().head<2>() += Eigen::Vector2d::Constant(pad_m);
  box.min().z() -= 0.5;  // the floor under the lowest point
  sim::RenderSettings s;
  s.view = sim::View::kTop;
  s.frame = box;
  s.width_px = std::clamp(width_px, 16, 8192);
  const double aspect = box.sizes().y() / std::max(1e-9, box.sizes().x());
  s.height_px = std::clamp(static_cast<int>(std::lround(s.width_px * aspect)), 16, 8192);
  return s;
}

core::RgbImage network_image(const PhotoOutcome& o, const scenes::Scene& scene, int width_px) {
  const Network& net = o.network;
  const sim::RenderSettings settings = network_view(net, width_px);
  core::RgbImage im = sim::render_scene(scene, settings);
  const sim::RenderProjection view = sim::render_projection(scene, settings);
  // White, red and black stand apart from every class colour of the render.
  const std::uint8_t kept[3] = {255, 255, 255}, gross[3] = {220, 20, 20}, check[3] = {0, 0, 0};
  const std::uint8_t camera[3] = {250, 140, 0}, axis[3] = {40, 40, 40};
  for (std::size_t t = 0; t < net.tie_points.size(); ++t) {
    const bool removed = o.fine.removed.size() == net.tie_points.size() && o.fine.removed[t] != Removal::kKept;
    draw_square(&im, view.pixel_of(net.tie_points[t].truth_m), removed ? 2 : 1, removed ? gross : kept);
  }
  for (const TiePoint& t : net.check_points) draw_square(&im, view.pixel_of(t.truth_m), 1, check);
  // Each camera's optical axis, drawn from its centre to where it meets the mean tie-point
  // distance, then the centre on top.
  const double reach_m = 0.5 * (net.settings.distance_min_m + net.settings.distance_max_m);
  for (const Eigen::Isometry3d& T : net.T_world_camera) {
    const Eigen::Vector3d c = T.translation(), z = T.linear().col(2);
    draw_line(&im, view.pixel_of(c), view.pixel_of(c + reach_m * z), axis);
  }
  for (const Eigen::Isometry3d& T : net.T_world_camera) draw_square(&im, view.pixel_of(T.translation()), 3, camera);
  return im;
}

}  // namespace granary::photo
