#include <pcl/registration/gicp.h>

#include "method_impl.hpp"

namespace granary::registration::detail {

MethodOutput align_gicp(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                        const RegistrationSettings& s) {
  using Gicp = pcl::GeneralizedIterativeClosestPoint<Point, Point>;
  return align_correspondences<Gicp>(source, target, init, s,
                                     [&](Gicp& gicp) { gicp.setCorrespondenceRandomness(s.gicp_covariance_k); });
}

}  // namespace granary::registration::detail
