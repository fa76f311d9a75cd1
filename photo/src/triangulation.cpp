#include "granary/photo/triangulation.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "granary/photo/bundle_costs.hpp"

namespace granary::photo {
namespace {

Eigen::Vector3d closest_point_of_rays(const CameraSet& cameras, const std::vector<ImagePoint>& points) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  const Camera camera = camera_with(cameras.camera, cameras.iop);
  for (const ImagePoint& p : points) {
    const Eigen::Isometry3d T = T_world_camera_of(cameras.eops[p.image]);
    const Eigen::Vector3d d = T.linear() * ray_in_camera(camera, p.pixel);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += P;
    b += P * T.translation();
  }
  return A.ldlt().solve(b);
}

}  // namespace

Triangulated triangulate(const CameraSet& cameras, const std::vector<ImagePoint>& points) {
  Triangulated out;
  if (points.size() < 2) return out;
  Eigen::Vector3d x = closest_point_of_rays(cameras, points);
  const int n = static_cast<int>(points.size());
  Eigen::MatrixXd J(2 * n, 3);
  Eigen::VectorXd r(2 * n);
  for (int iteration = 0; iteration < 10; ++iteration) {
    for (int i = 0; i < n; ++i) {
      const CollinearityCost cost{points[i].pixel, static_cast<double>(cameras.camera.width_px),
                                  static_cast<double>(cameras.camera.height_px), 1.0};
      using Jet = ceres::Jet<double, 3>;
      Jet eop[kEopSize], iop[kIopSize], point[3], res[2];
      for (int k = 0; k < kEopSize; ++k) eop[k] = Jet(cameras.eops[points[i].image][k]);
      for (int k = 0; k < kIopSize; ++k) iop[k] = Jet(cameras.iop[k]);
      for (int k = 0; k < 3; ++k) point[k] = Jet(x[k], k);
      cost(eop, iop, point, res);
      for (int row = 0; row < 2; ++row) {
        r[2 * i + row] = res[row].a;
        J.row(2 * i + row) = res[row].v.transpose();
      }
    }
    const Eigen::Vector3d step = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    x += step;
    if (step.norm() < 1e-12 * (1.0 + x.norm())) break;
  }
  const Eigen::Matrix3d N = J.transpose() * J;
  out.valid = std::isfinite(x.sum()) && N.determinant() > 0.0;
  out.point_m = x;
  out.covariance_m2 = N.inverse();
  out.rms_px = std::sqrt(r.squaredNorm() / (2.0 * n));
  return out;
}

}  // namespace granary::photo
