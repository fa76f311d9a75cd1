#include "granary/photo/network_covariance.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <utility>

#include "granary/photo/bundle_costs.hpp"

namespace granary::photo {

CameraCovariance camera_covariance(const Network& net, const FineResult& fine, const FineSettings& s) {
  CameraCovariance out;
  NetworkEstimate e = fine.estimate;
  ceres::Problem problem;
  add_fine_residuals(net, fine.planes, fine.removed, s, &e, &problem);
  std::vector<const double*> blocks;
  for (const EopBlock& eop : e.cameras.eops) {
    if (!problem.HasParameterBlock(eop.data())) return out;  // an image without kept tie points
    blocks.push_back(eop.data());
  }
  if (!problem.HasParameterBlock(e.cameras.iop.data())) return out;
  blocks.push_back(e.cameras.iop.data());
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (std::size_t j = i; j < blocks.size(); ++j) pairs.emplace_back(blocks[i], blocks[j]);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;  // fails, rather than guesses, on a rank-deficient datum
  // Eigen's QR, not SuiteSparse's: with two trials at once (a sweep's --jobs 2) SuiteSparse's
  // gave covariances that differ in the last bits from one trial at a time.
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  options.num_threads = s.threads;
  ceres::Covariance covariance(options);
  if (!covariance.Compute(pairs, &problem)) return out;
  const auto size = static_cast<Eigen::Index>(kEopSize * e.cameras.eops.size() + kIopSize);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(size, size);
  if (!covariance.GetCovarianceMatrix(blocks, m.data())) return out;
  out.covariance = m;
  return out;
}

PointCovariance point_covariance(const CameraSet& cameras, const CameraCovariance& covariance,
                                 const std::vector<ImagePoint>& image_points, const Eigen::Vector3d& point_m,
                                 double pixel_sigma_px) {
  PointCovariance out;
  const auto n = static_cast<Eigen::Index>(image_points.size());
  const auto iop_at = static_cast<Eigen::Index>(kEopSize * cameras.eops.size());
  Eigen::MatrixXd A(2 * n, 3), B = Eigen::MatrixXd::Zero(2 * n, iop_at + kIopSize);
  using Jet = ceres::Jet<double, kEopSize + kIopSize + 3>;
  for (Eigen::Index i = 0; i < n; ++i) {
    const ImagePoint& p = image_points[static_cast<std::size_t>(i)];
    const CollinearityCost cost{p.pixel, static_cast<double>(cameras.camera.width_px),
                                static_cast<double>(cameras.camera.height_px), 1.0};
    Jet eop[kEopSize], iop[kIopSize], point[3], res[2];
    for (int k = 0; k < kEopSize; ++k) eop[k] = Jet(cameras.eops[p.image][k], k);
    for (int k = 0; k < kIopSize; ++k) iop[k] = Jet(cameras.iop[k], kEopSize + k);
    for (int k = 0; k < 3; ++k) point[k] = Jet(point_m[k], kEopSize + kIopSize + k);
    cost(eop, iop, point, res);
    for (int row = 0; row < 2; ++row) {
      const Eigen::Index r = 2 * i + row;
      A.row(r) = res[row].v.tail<3>().transpose();
      B.block<1, kEopSize>(r, kEopSize * p.image) = res[row].v.head<kEopSize>().transpose();
      B.block<1, kIopSize>(r, iop_at) = res[row].v.segment<kIopSize>(kEopSize).transpose();
    }
  }
  const Eigen::Matrix3d N = A.transpose() * A;
  if (!(N.determinant() > 0.0)) return out;
  const Eigen::Matrix3d N_inv = N.inverse();
  out.valid = true;
  out.from_image_noise = pixel_sigma_px * pixel_sigma_px * N_inv;
  if (covariance.valid() && covariance.covariance.rows() == B.cols()) {
    // The point moves with the cameras as dX = -N^-1 A^T B dtheta (the least-squares point of
    // the rays as the cameras vary); its observations are independent of the adjustment's.
    const Eigen::MatrixXd G = N_inv * A.transpose() * B;
    out.from_cameras = G * covariance.covariance * G.transpose();
  }
  return out;
}

}  // namespace granary::photo
