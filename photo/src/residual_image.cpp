#include "granary/photo/residual_image.hpp"

#include <algorithm>
#include <cmath>

namespace granary::photo {
namespace {

void line(core::RgbImage* im, Eigen::Vector2d a, Eigen::Vector2d b, const std::uint8_t colour[3]) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
    im->set(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())), colour);
  }
}

}  // namespace

core::RgbImage residual_image(const PhotoOutcome& o, int width_px, double magnify) {
  const Network& net = o.network;
  std::vector<int> count(net.T_world_camera.size(), 0);
  for (const TiePoint& t : net.tie_points)
    for (const Observation& obs : t.observations) ++count[obs.image];
  const int image = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  const double scale = std::min(1.0, static_cast<double>(width_px) / net.camera.width_px);
  core::RgbImage im(static_cast<int>(net.camera.width_px * scale), static_cast<int>(net.camera.height_px * scale), 255);
  const std::uint8_t kept[3] = {30, 90, 200}, gross[3] = {220, 40, 40}, dot[3] = {0, 0, 0};
  const CameraSet& cams = o.fine.estimate.cameras;
  for (std::size_t t = 0; t < net.tie_points.size(); ++t) {
    for (const Observation& obs : net.tie_points[t].observations) {
      if (obs.image != image) continue;
      Eigen::Vector2d px;
      project(cams.eops[image].data(), cams.iop.data(), o.fine.estimate.points_m[t].data(), cams.camera.width_px,
              cams.camera.height_px, px.data());
      const Eigen::Vector2d a = obs.pixel * scale;
      const Eigen::Vector2d b = a + (px - obs.pixel) * magnify * scale;
      const bool removed = o.fine.removed[t] != Removal::kKept;
      line(&im, a, removed ? a + (b - a).normalized() * 12.0 : b, removed ? gross : kept);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) im.set(static_cast<int>(a.x()) + dx, static_cast<int>(a.y()) + dy, dot);
    }
  }
  return im;
}

}  // namespace granary::photo
