#include <pcl/registration/icp.h>

#include "method_impl.hpp"

namespace granary::registration::detail {

MethodOutput align_icp(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                       const RegistrationSettings& s) {
  using Icp = pcl::IterativeClosestPoint<Point, Point>;
  return align_correspondences<Icp>(
      source, target, init, s, [&](Icp& icp) { icp.setUseReciprocalCorrespondences(s.reciprocal_correspondences); });
}

}  // namespace granary::registration::detail
