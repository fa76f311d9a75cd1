#include "granary/sim/render.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "granary/scenes/mesh_file.hpp"
#include "granary/sim/embree_scene.hpp"

namespace granary::sim {
namespace {

struct Camera {
  Eigen::Vector3d direction;  // unit, the way the rays go
  Eigen::Vector3d right;
  Eigen::Vector3d up;
};

Camera camera_for(View view) {
  Camera c;
  switch (view) {
    case View::kTop:
      c.direction = -Eigen::Vector3d::UnitZ();
      c.right = Eigen::Vector3d::UnitX();
      break;
    case View::kSide:
      c.direction = Eigen::Vector3d::UnitY();
      c.right = Eigen::Vector3d::UnitX();
      break;
    case View::kIso:
      c.direction = Eigen::Vector3d(0.55, 0.85, -0.75).normalized();
      break;
  }
  if (view == View::kIso) c.right = c.direction.cross(Eigen::Vector3d::UnitZ()).normalized();
  c.up = c.right.cross(c.direction).normalized();
  return c;
}

}  // namespace

std::string to_string(View view) {
  switch (view) {
    case View::kTop:
      return "top";
    case View::kSide:
      return "side";
    case View::kIso:
      return "iso";
  }
  return "?";
}

Eigen::Vector2d RenderProjection::pixel_of(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - centre;
  return {0.5 * width_px + d.dot(right) / metres_per_px, 0.5 * height_px - d.dot(up) / metres_per_px};
}

RenderProjection render_projection(const scenes::Scene& scene, const RenderSettings& settings) {
  const Camera cam = camera_for(settings.view);
  const Eigen::AlignedBox3d box = settings.frame.isEmpty() ? scene.bounds() : settings.frame;
  double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300, depth_lo = 1e300;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
    u_lo = std::min(u_lo, corner.dot(cam.right));
    u_hi = std::max(u_hi, corner.dot(cam.right));
    v_lo = std::min(v_lo, corner.dot(cam.up));
    v_hi = std::max(v_hi, corner.dot(cam.up));
    depth_lo = std::min(depth_lo, corner.dot(cam.direction));
  }
  RenderProjection view;
  view.width_px = settings.width_px;
  view.height_px = settings.height_px;
  const double margin = 1.06;
  view.metres_per_px =
      margin * std::max((u_hi - u_lo) / settings.width_px, (v_hi - v_lo) / settings.height_px) + 1e-12;
  view.right = cam.right;
  view.up = cam.up;
  view.direction = cam.direction;
  view.centre = 0.5 * (u_lo + u_hi) * cam.right + 0.5 * (v_lo + v_hi) * cam.up + (depth_lo - 1.0) * cam.direction;
  return view;
}

core::RgbImage render_scene(const scenes::Scene& scene, const RenderSettings& settings) {
  if (settings.width_px < 16 || settings.height_px < 16 || settings.width_px > 8192 || settings.height_px > 8192) {
    throw std::invalid_argument("render: expected an image size in [16, 8192] pixels");
  }
  const RayCaster caster(scene);
  const scenes::Mesh& mesh = scene.mesh();
  // Each face's own normal (its winding's): a face seen from behind is cut away.
  std::vector<Eigen::Vector3d> face_normal(mesh.n_faces());
  for (const auto& f : mesh.faces()) {
    Eigen::Vector3d v[3];
    int k = 0;
    for (auto vh : mesh.fv_range(f)) {
      const auto& p = mesh.point(vh);
      v[k++] = {p[0], p[1], p[2]};
    }
    face_normal[f.idx()] = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
  }

  const RenderProjection view = render_projection(scene, settings);
  const int W = settings.width_px, H = settings.height_px;
  const double metres_per_px = view.metres_per_px;
  const Camera cam{view.direction, view.right, view.up};
  const Eigen::Vector3d& centre = view.centre;
  const Eigen::Vector3d light = Eigen::Vector3d(-0.35, -0.55, -1.0).normalized();
  const bool cut_roof = settings.view != View::kSide;

  core::RgbImage image(W, H, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (int x = 0; x < W; ++x) {
        const Eigen::Vector3d origin =
            centre + ((x + 0.5) - 0.5 * W) * metres_per_px * cam.right + (0.5 * H - (y + 0.5)) * metres_per_px * cam.up;
        Ray ray;
        ray.origin = origin.cast<float>();
        ray.direction = cam.direction.cast<float>();
        std::array<std::uint8_t, 3> rgb = {236, 238, 241};  // background
        for (int skip = 0; skip < 64; ++skip) {
          const RayHit hit = caster.cast(ray);
          if (!hit.hit) break;
          const Eigen::Vector3d& n = face_normal[hit.face];
          const scenes::SemanticClass c = scene.truth(hit.face).semantic;
          const bool back = n.dot(cam.direction) > 0.0;
          if (back || (cut_roof && c == scenes::SemanticClass::kRoof)) {
            ray.near_m = static_cast<float>(hit.range_m) + 1e-3f;
            continue;
          }
          const double shade = 0.35 + 0.65 * std::abs(n.dot(light));
          const auto base = scenes::class_colour(c);
          for (int k = 0; k < 3; ++k) rgb[k] = static_cast<std::uint8_t>(std::min(255.0, base[k] * shade));
          break;
        }
        std::copy(rgb.begin(), rgb.end(), image.rgb.begin() + (static_cast<std::size_t>(y) * W + x) * 3);
      }
    }
  });
  return image;
}

}  // namespace granary::sim
