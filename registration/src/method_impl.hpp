// Internal: one function per registration method, on clouds already centred by register_pair.
#pragma once

#include <Eigen/Core>

#include "granary/registration/method.hpp"

namespace granary::registration::detail {

struct MethodOutput {
  Eigen::Matrix4f T_target_source = Eigen::Matrix4f::Identity();
  int iterations = 0;
};

// Exposes the iteration count PCL keeps protected in every Registration subclass.
template <class Registration>
class Counted : public Registration {
 public:
  int iterations() const { return this->nr_iterations_; }
};

// A correspondence-based method (ICP, point-to-plane ICP, GICP) from `init`: `configure` sets
// the method's own options, then the settings they all share.
template <class Method, class CloudPtr, class Configure>
MethodOutput align_correspondences(const CloudPtr& source, const CloudPtr& target, const Eigen::Matrix4f& init,
                                   const RegistrationSettings& s, Configure&& configure) {
  Counted<Method> method;
  configure(method);
  method.setInputSource(source);
  method.setInputTarget(target);
  method.setMaxCorrespondenceDistance(s.max_correspondence_distance_m);
  method.setMaximumIterations(s.max_iterations);
  method.setTransformationEpsilon(s.transformation_epsilon);
  method.setEuclideanFitnessEpsilon(s.euclidean_fitness_epsilon);
  typename Method::PointCloudSource aligned;
  method.align(aligned, init);
  return {method.getFinalTransformation(), method.iterations()};
}

MethodOutput align_icp(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                       const RegistrationSettings& settings);
MethodOutput align_point_to_plane_icp(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                                      const RegistrationSettings& settings);
MethodOutput align_ndt(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                       const RegistrationSettings& settings);
MethodOutput align_gicp(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                        const RegistrationSettings& settings);

}  // namespace granary::registration::detail
