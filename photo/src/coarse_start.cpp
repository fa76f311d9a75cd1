#include "granary/photo/coarse_start.hpp"

#include <ceres/ceres.h>

#include <cmath>

#include "granary/core/random.hpp"
#include "granary/core/units.hpp"
#include "granary/photo/bundle_costs.hpp"
#include "granary/photo/collinearity_jacobian.hpp"

namespace granary::photo {

CoarseSettings coarse_settings(const NetworkSettings& network) {
  CoarseSettings s;
  s.seed = core::derive_seed(network.seed, core::stream_id("photo.coarse"));
  s.pixel_sigma_px = std::max(network.pixel_noise_px, 0.1);
  s.nominal = network.camera;
  s.nominal.x0_m = s.nominal.y0_m = 0.0;
  s.nominal.k1 = s.nominal.k2 = s.nominal.k3 = s.nominal.p1 = s.nominal.p2 = 0.0;
  // The marked focal length: the true principal distance to the nearest tenth of a millimetre.
  s.nominal.principal_distance_m = std::round(network.camera.principal_distance_m * 1e4) / 1e4;
  if (network.preset == NetworkPreset::kUav) {  // GNSS
    s.datum_position_sigma_m = 0.3;
    s.datum_attitude_sigma_deg = 0.2;
    s.position_sigma_m = 0.15;
    s.attitude_sigma_deg = 0.2;
  }
  return s;
}

std::vector<ImagePoint> image_points(const TiePoint& tie, int neighbour) {
  std::vector<ImagePoint> points;
  for (const Observation& o : tie.observations)
    points.push_back({o.image, neighbour < 0 ? o.pixel : o.neighbours[neighbour]});
  return points;
}

NetworkEstimate coarse_start(const Network& network, const CoarseSettings& s) {
  NetworkEstimate estimate;
  CameraSet& cameras = estimate.cameras;
  cameras.camera = s.nominal;
  cameras.iop = iop_block_of(s.nominal);
  // The datum error: a shift and a turn about the cameras' centroid, the same for every image.
  const std::size_t n = network.T_world_camera.size();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), shift, turn;
  for (const Eigen::Isometry3d& T : network.T_world_camera) centroid += T.translation() / static_cast<double>(n);
  for (int k = 0; k < 3; ++k) {
    shift[k] = s.datum_position_sigma_m * core::standard_normal(s.seed, 6 * n + k);
    turn[k] = s.datum_attitude_sigma_deg * core::kPi / 180.0 * core::standard_normal(s.seed, 6 * n + 3 + k);
  }
  Eigen::Isometry3d T_coarse_world = Eigen::Isometry3d::Identity();
  if (turn.norm() > 0.0) T_coarse_world.linear() = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
  T_coarse_world.translation() = centroid + shift - T_coarse_world.linear() * centroid;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Isometry3d T = T_coarse_world * network.T_world_camera[i];
    Eigen::Vector3d dp, da;
    for (int k = 0; k < 3; ++k) {
      dp[k] = s.position_sigma_m * core::standard_normal(s.seed, 6 * i + k);
      da[k] = s.attitude_sigma_deg * core::kPi / 180.0 * core::standard_normal(s.seed, 6 * i + 3 + k);
    }
    Eigen::Isometry3d T_coarse = T;
    T_coarse.translation() += dp;
    if (da.norm() > 0.0) T_coarse.linear() = Eigen::AngleAxisd(da.norm(), da.normalized()) * T.linear();
    cameras.eops.push_back(eop_block_of(T_coarse));
  }
  for (const TiePoint& tie : network.tie_points)
    estimate.points_m.push_back(triangulate(cameras, image_points(tie)).point_m);

  // The free adjustment: the coarse exterior orientations as weighted observations, the only datum.
  ceres::Problem problem;
  for (std::size_t t = 0; t < network.tie_points.size(); ++t) {
    for (const Observation& o : network.tie_points[t].observations) {
      problem.AddResidualBlock(
          new AnalyticCollinearityCost(o.pixel, cameras.camera.width_px, cameras.camera.height_px, s.pixel_sigma_px),
          new ceres::HuberLoss(3.0), cameras.eops[o.image].data(), cameras.iop.data(), estimate.points_m[t].data());
    }
  }
  for (EopBlock& eop : cameras.eops) {
    if (!problem.HasParameterBlock(eop.data())) continue;
    problem.AddResidualBlock(EopPriorCost::create(eop, s.attitude_sigma_deg * core::kPi / 180.0, s.position_sigma_m),
                             nullptr, eop.data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  cameras.camera = camera_with(cameras.camera, cameras.iop);
  return estimate;
}

}  // namespace granary::photo
