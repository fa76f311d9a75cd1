#include <pcl/registration/gicp.h>

#include "method_impl.hpp"

namespace granary::registration::detail {

MethodOutput align_gicp(const Cloud::Ptr& source, const Cloud::Ptr& target,
                        const Eigen::Matrix4f& init, const RegistrationSettings& s) {
  Counted<pcl::GeneralizedIterativeClosestPoint<Point, Point>> gicp;
  gicp.setCorrespondenceRandomness(s.gicp_covariance_k);
  return align_correspondences(gicp, source, target, init, s);
}

}  // namespace granary::registration::detail
