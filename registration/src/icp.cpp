#include <pcl/registration/icp.h>

#include "method_impl.hpp"

namespace granary::registration::detail {

MethodOutput align_icp(const Cloud::Ptr& source, const Cloud::Ptr& target,
                       const Eigen::Matrix4f& init, const RegistrationSettings& s) {
  Counted<pcl::IterativeClosestPoint<Point, Point>> icp;
  icp.setUseReciprocalCorrespondences(s.reciprocal_correspondences);
  return align_correspondences(icp, source, target, init, s);
}

}  // namespace granary::registration::detail
