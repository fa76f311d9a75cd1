#include "granary/photo/camera.hpp"

namespace granary::photo {

IopBlock iop_block_of(const Camera& c) {
  return {c.principal_distance_px(), c.x0_m / c.pixel_pitch_m, c.y0_m / c.pixel_pitch_m, c.k1, c.k2, c.k3, c.p1, c.p2};
}

Camera camera_with(const Camera& camera, const IopBlock& b) {
  Camera c = camera;
  c.principal_distance_m = b[0] * c.pixel_pitch_m;
  c.x0_m = b[1] * c.pixel_pitch_m;
  c.y0_m = b[2] * c.pixel_pitch_m;
  c.k1 = b[3];
  c.k2 = b[4];
  c.k3 = b[5];
  c.p1 = b[6];
  c.p2 = b[7];
  return c;
}

EopBlock eop_block_of(const Eigen::Isometry3d& T_world_camera) {
  const Eigen::Matrix3d R_camera_world = T_world_camera.linear().transpose();
  const Eigen::AngleAxisd aa(R_camera_world);
  const Eigen::Vector3d v = aa.angle() * aa.axis();
  const Eigen::Vector3d centre = T_world_camera.translation();
  return {v.x(), v.y(), v.z(), centre.x(), centre.y(), centre.z()};
}

Eigen::Isometry3d T_world_camera_of(const EopBlock& b) {
  const Eigen::Vector3d v(b[0], b[1], b[2]);
  const double angle = v.norm();
  const Eigen::Matrix3d R_camera_world =
      angle > 0.0 ? Eigen::AngleAxisd(angle, v / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_camera_world.transpose();
  T.translation() = Eigen::Vector3d(b[3], b[4], b[5]);
  return T;
}

bool project_point(const Camera& camera, const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3d& point_world,
                   Eigen::Vector2d* pixel) {
  const EopBlock eop = eop_block_of(T_world_camera);
  const IopBlock iop = iop_block_of(camera);
  return project(eop.data(), iop.data(), point_world.data(), camera.width_px, camera.height_px, pixel->data());
}

Eigen::Vector3d ray_in_camera(const Camera& camera, const Eigen::Vector2d& pixel) {
  const IopBlock iop = iop_block_of(camera);
  const double xd = (pixel.x() - 0.5 * camera.width_px - iop[1]) / iop[0];
  const double yd = (pixel.y() - 0.5 * camera.height_px - iop[2]) / iop[0];
  double x = xd, y = yd;
  for (int i = 0; i < 50; ++i) {
    double dx, dy;
    brown_distortion(iop.data(), x, y, &dx, &dy);
    x = xd - dx;
    y = yd - dy;
  }
  return Eigen::Vector3d(x, y, 1.0).normalized();
}

}  // namespace granary::photo
