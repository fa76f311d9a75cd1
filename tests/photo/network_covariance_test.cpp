#include "granary/photo/network_covariance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "granary/core/random.hpp"
#include "granary/photo/photo_report.hpp"
#include "granary/scenes/scene_spec.hpp"
#include "granary/scenes/scene_yaml.hpp"

namespace granary::photo {
namespace {

const scenes::Scene& warehouse() {
  static const scenes::Scene scene = scenes::build_scene(scenes::scene_spec_from_argument("warehouse-equipment"));
  return scene;
}

// Three cameras converging on a point 5 m ahead, seen without noise.
CameraSet three_cameras(const Eigen::Vector3d& point, std::vector<ImagePoint>* image_points) {
  CameraSet cams;
  cams.iop = iop_block_of(cams.camera);
  for (double x : {-1.0, 0.0, 1.0}) {
    const Eigen::Vector3d centre(x, 0.0, 0.0);
    const Eigen::Vector3d z = (point - centre).normalized(), xa = Eigen::Vector3d::UnitY().cross(z).normalized();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << xa, z.cross(xa), z;
    T.translation() = centre;
    cams.eops.push_back(eop_block_of(T));
    Eigen::Vector2d px;
    project_point(cams.camera, T, point, &px);
    image_points->push_back({static_cast<int>(cams.eops.size()) - 1, px});
  }
  return cams;
}

TEST(PointCovariance, TheCamerasPartMatchesTheScatterOfPointsThroughPerturbedCameras) {
  const Eigen::Vector3d point(0.2, -0.1, 5.0);
  std::vector<ImagePoint> obs;
  const CameraSet cams = three_cameras(point, &obs);
  // Every camera's centre 5 mm and attitude 1 mrad per axis, the principal distance 2 px.
  CameraCovariance cov;
  const int size = kEopSize * 3 + kIopSize;
  cov.covariance = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      cov.covariance(kEopSize * i + k, kEopSize * i + k) = 1e-6;
      cov.covariance(kEopSize * i + 3 + k, kEopSize * i + 3 + k) = 25e-6;
    }
  }
  cov.covariance(kEopSize * 3, kEopSize * 3) = 4.0;
  const PointCovariance c = point_covariance(cams, cov, obs, point, 0.5);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.from_image_noise.trace(), 0.25 * triangulate(cams, obs).covariance_m2.trace(), 1e-12);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  const int samples = 2000;
  for (int n = 0; n < samples; ++n) {
    CameraSet moved = cams;
    for (int i = 0; i < size; ++i) {
      const double sigma = std::sqrt(cov.covariance(i, i));
      double* value = i < kEopSize * 3 ? &moved.eops[i / kEopSize][i % kEopSize] : &moved.iop[i - kEopSize * 3];
      *value += sigma * core::standard_normal(77, static_cast<std::uint64_t>(n) * size + i);
    }
    const Eigen::Vector3d d = triangulate(moved, obs).point_m - point;
    scatter += d * d.transpose() / samples;
  }
  EXPECT_NEAR(scatter.trace(), c.from_cameras.trace(), 0.1 * c.from_cameras.trace());
  EXPECT_NEAR(scatter(2, 2), c.from_cameras(2, 2), 0.1 * c.from_cameras(2, 2));  // the depth, the largest
}

TEST(CameraCovariance, IsSymmetricWithAPositiveVarianceForEveryParameter) {
  PhotoExperiment e = photo_experiment(NetworkPreset::kCloseRange, 24);
  e.network.tie_point_count = 80;
  e.network.check_point_count = 10;
  derive_settings(&e);
  const PhotoOutcome out = run_photo(e, warehouse());
  ASSERT_TRUE(out.camera_covariance.valid());
  const auto n = static_cast<Eigen::Index>(kEopSize * out.network.T_world_camera.size() + kIopSize);
  ASSERT_EQ(out.camera_covariance.covariance.rows(), n);
  EXPECT_LT((out.camera_covariance.covariance - out.camera_covariance.covariance.transpose()).norm(),
            1e-9 * out.camera_covariance.covariance.norm());
  for (Eigen::Index i = 0; i < n; ++i) EXPECT_GT(out.camera_covariance.covariance(i, i), 0.0) << i;
}

// The held-back check of docs/photo.md ("Check points against the covariance"), seeds 600-607
// (the bands were set from seeds 1000-1047 before these were run): the check points' error is
// well beyond what the image noise gives through exact cameras, and the cameras' own covariance
// accounts for most of it; the median of the seeds' ratios, as one seed's check points share one
// camera error and a seed in 50 leaves the coarse start's datum uncaught.
TEST(CameraCovariance, UavCheckPointsNeedTheCamerasPartOfTheCovariance) {
  std::vector<double> full, exact;
  for (std::uint64_t seed = 600; seed < 608; ++seed) {
    const PhotoReport r = make_report(run_photo(photo_experiment(NetworkPreset::kUav, seed), warehouse()));
    ASSERT_TRUE(r.camera_covariance_valid) << seed;
    full.push_back(r.check_rmse_m / r.check_predicted_rmse_m);
    exact.push_back(r.check_rmse_m / r.check_predicted_exact_cameras_rmse_m);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  EXPECT_GT(median(exact), 1.5);
  EXPECT_GT(median(full), 0.8);
  EXPECT_LT(median(full), 1.6);
}

}  // namespace
}  // namespace granary::photo
