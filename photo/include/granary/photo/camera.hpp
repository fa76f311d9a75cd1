// A frame camera: interior orientation (principal distance, principal point), Brown's additional
// parameters, the sensor's size and pitch, and the collinearity projection the adjustment uses.
#pragma once

#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <array>

namespace granary::photo {

// Camera frame: x right, y down (image rows), z along the optical axis towards the scene.
// Image coordinates are on the sensor, in metres from the image centre, x right and y down;
// pixels count from the top-left corner of the top-left pixel.
struct Camera {
  double principal_distance_m = 0.020;  // c
  double x0_m = 0.0;                    // principal point, from the image centre
  double y0_m = 0.0;
  // Brown's additional parameters on the normalised image plane (x/z, y/z), dimensionless; the
  // distortion is added to the ideal point (docs/photo.md, "Sign convention").
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;
  double p1 = 0.0, p2 = 0.0;
  int width_px = 5184;  // Canon 7D class
  int height_px = 3456;
  double pixel_pitch_m = 4.3e-6;

  double principal_distance_px() const { return principal_distance_m / pixel_pitch_m; }
  // Ground sample distance at a distance along the optical axis.
  double gsd_m(double distance_m) const { return distance_m * pixel_pitch_m / principal_distance_m; }
};

// The adjusted interior block: c, x0, y0 in pixels, then K1 K2 K3 P1 P2 (kIopSize values).
constexpr int kIopSize = 8;
// The adjusted exterior block: the angle-axis of R_camera_world, then the projection centre in
// world coordinates, metres (kEopSize values). Rotation first, as Ceres' rotation.h.
constexpr int kEopSize = 6;
using IopBlock = std::array<double, kIopSize>;
using EopBlock = std::array<double, kEopSize>;

IopBlock iop_block_of(const Camera& camera);
// The camera with its interior and additional parameters taken from BLOCK (size and pitch kept).
Camera camera_with(const Camera& camera, const IopBlock& block);
EopBlock eop_block_of(const Eigen::Isometry3d& T_world_camera);
Eigen::Isometry3d T_world_camera_of(const EopBlock& block);

// Brown's distortion of a normalised point (x, y): dx, dy added to it.
template <class T>
void brown_distortion(const T* iop, const T& x, const T& y, T* dx, T* dy) {
  const T r2 = x * x + y * y;
  const T radial = iop[3] * r2 + iop[4] * r2 * r2 + iop[5] * r2 * r2 * r2;
  *dx = x * radial + iop[6] * (r2 + T(2) * x * x) + T(2) * iop[7] * x * y;
  *dy = y * radial + iop[7] * (r2 + T(2) * y * y) + T(2) * iop[6] * x * y;
}

// Collinearity: world point -> pixel (u right, v down) for an image of WIDTH x HEIGHT pixels.
// Returns false when the point is behind the camera. Templated for Ceres' automatic derivatives.
template <class T>
bool project(const T* eop, const T* iop, const T* point_world, double width_px, double height_px, T* pixel) {
  const T d[3] = {point_world[0] - eop[3], point_world[1] - eop[4], point_world[2] - eop[5]};
  T p[3];
  ceres::AngleAxisRotatePoint(eop, d, p);
  const T x = p[0] / p[2];
  const T y = p[1] / p[2];
  T dx, dy;
  brown_distortion(iop, x, y, &dx, &dy);
  pixel[0] = T(0.5 * width_px) + iop[1] + iop[0] * (x + dx);
  pixel[1] = T(0.5 * height_px) + iop[2] + iop[0] * (y + dy);
  return p[2] > T(0);
}

// The pixel of a world point through CAMERA at T_world_camera; false when behind the camera.
bool project_point(const Camera& camera, const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3d& point_world,
                   Eigen::Vector2d* pixel);

// The unit ray (camera frame) through a pixel: the inverse of the distortion by fixed-point
// iteration, which converges for the distortions of real lenses (|dx| << |x|).
Eigen::Vector3d ray_in_camera(const Camera& camera, const Eigen::Vector2d& pixel);

}  // namespace granary::photo
