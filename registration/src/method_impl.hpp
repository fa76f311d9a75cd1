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

// The settings every correspondence-based method shares (ICP, point-to-plane ICP, GICP), then
// the alignment from `init`; each method sets its own options on `method` first.
template <class Method, class CloudPtr>
MethodOutput align_correspondences(Counted<Method>& method, const CloudPtr& source, const CloudPtr& target,
                                   const Eigen::Matrix4f& init, const RegistrationSettings& s) {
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

MethodOutput align_icp(const Cloud::Ptr& source, const Cloud::Ptr& target,
                       const Eigen::Matrix4f& init, const RegistrationSettings& settings);
MethodOutput align_point_to_plane_icp(const Cloud::Ptr& source, const Cloud::Ptr& target,
                                      const Eigen::Matrix4f& init, const RegistrationSettings& settings);
MethodOutput align_ndt(const Cloud::Ptr& source, const Cloud::Ptr& target,
                       const Eigen::Matrix4f& init, const RegistrationSettings& settings);
MethodOutput align_gicp(const Cloud::Ptr& source, const Cloud::Ptr& target,
                        const Eigen::Matrix4f& init, const RegistrationSettings& settings);

}  // namespace granary::registration::detail
