#include <pcl/registration/ndt.h>

#include "method_impl.hpp"

namespace granary::registration::detail {

MethodOutput align_ndt(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                       const RegistrationSettings& s) {
  Counted<pcl::NormalDistributionsTransform<Point, Point>> ndt;
  ndt.setResolution(static_cast<float>(s.ndt_resolution_m));
  ndt.setStepSize(s.ndt_step_size_m);
  ndt.setMaximumIterations(s.max_iterations);
  ndt.setTransformationEpsilon(s.transformation_epsilon);
  ndt.setInputSource(source);
  ndt.setInputTarget(target);
  Cloud aligned;
  ndt.align(aligned, init);
  return {ndt.getFinalTransformation(), ndt.iterations()};
}

}  // namespace granary::registration::detail
