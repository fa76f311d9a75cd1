#include "granary/registration/method.hpp"

#include <pcl/common/centroid.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "granary/registration/native_engine.hpp"
#include "method_impl.hpp"

namespace granary::registration {
namespace {

void require(bool condition, const std::string& field, const std::string& expected) {
  if (!condition) throw std::invalid_argument(field + ": expected " + expected);
}

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = t;
  return T;
}

bool is_finite_rigid(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-3 && R.determinant() > 0;
}

// Inlier statistics of T * source against target, within the correspondence distance.
void score(const Cloud& source, const pcl::KdTreeFLANN<Point>& target_tree, const Eigen::Isometry3d& T,
           double max_distance_m, RegistrationResult& r) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  std::vector<int> index(1);
  std::vector<float> sq_distance(1);
  const double max_sq = max_distance_m * max_distance_m;
  std::size_t inliers = 0;
  double sum_sq = 0.0;
  for (const auto& p : source) {
    Point q;
    q.getVector3fMap() = R * p.getVector3fMap() + t;
    if (target_tree.nearestKSearch(q, 1, index, sq_distance) == 1 && sq_distance[0] <= max_sq) {
      ++inliers;
      sum_sq += sq_distance[0];
    }
  }
  r.inlier_ratio = source.empty() ? 0.0 : static_cast<double>(inliers) / source.size();
  r.fitness_m2 = inliers > 0 ? sum_sq / inliers : 0.0;
  r.inlier_rmse_m = std::sqrt(r.fitness_m2);
}

bool is_native(Method method) { return method == Method::kGicpNative || method == Method::kPointToPlaneNative; }

// Runs a PCL method about the target's centroid: PCL's float solvers (and the BFGS inside its
// GICP) lose accuracy far from the origin. T = C^-1 * T_c * C with C = translation(-centroid).
detail::MethodOutput run_pcl_centred(Method method, const Cloud& source, const Cloud& target,
                                     const Eigen::Isometry3d& T_target_source_init,
                                     const RegistrationSettings& settings, Eigen::Isometry3d& T_target_source) {
  Eigen::Vector4d centroid = Eigen::Vector4d::Zero();
  pcl::compute3DCentroid(target, centroid);
  const Eigen::Isometry3d C = translation(-centroid.head<3>());
  const Cloud::Ptr source_c = transformed(source, C);
  const Cloud::Ptr target_c = transformed(target, C);
  const Eigen::Matrix4f init_c = (C * T_target_source_init * C.inverse()).matrix().cast<float>();
  detail::MethodOutput out;
  switch (method) {
    case Method::kIcp:
      out = detail::align_icp(source_c, target_c, init_c, settings);
      break;
    case Method::kPointToPlaneIcp:
      out = detail::align_point_to_plane_icp(source_c, target_c, init_c, settings);
      break;
    case Method::kNdt:
      out = detail::align_ndt(source_c, target_c, init_c, settings);
      break;
    case Method::kGicp:
      out = detail::align_gicp(source_c, target_c, init_c, settings);
      break;
    case Method::kGicpNative:
    case Method::kPointToPlaneNative:
      throw std::logic_error("run_pcl_centred: not a PCL method");
  }
  Eigen::Isometry3d T_c(out.T_target_source.cast<double>());
  // Re-orthonormalise: the float solve leaves a rotation slightly off SO(3).
  T_c.linear() = Eigen::Quaterniond(T_c.linear()).normalized().toRotationMatrix();
  T_target_source = C.inverse() * T_c * C;
  return out;
}

}  // namespace

std::string to_string(Method method) {
  switch (method) {
    case Method::kIcp:
      return "icp";
    case Method::kPointToPlaneIcp:
      return "p2plane_icp";
    case Method::kNdt:
      return "ndt";
    case Method::kGicp:
      return "gicp";
    case Method::kGicpNative:
      return "gicp_native";
    case Method::kPointToPlaneNative:
      return "p2plane_native";
  }
  return "unknown";
}

std::string display_name(Method method) {
  switch (method) {
    case Method::kIcp:
      return "ICP";
    case Method::kPointToPlaneIcp:
      return "Point-to-Plane ICP";
    case Method::kNdt:
      return "NDT";
    case Method::kGicp:
      return "GICP";
    case Method::kGicpNative:
      return "GICP (native)";
    case Method::kPointToPlaneNative:
      return "P2Pl ICP (native)";
  }
  return "unknown";
}

std::optional<Method> method_from_string(const std::string& name) {
  for (Method m : all_methods()) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

std::vector<Method> all_methods() {
  return {Method::kIcp,  Method::kPointToPlaneIcp, Method::kNdt,
          Method::kGicp, Method::kGicpNative,      Method::kPointToPlaneNative};
}

void RegistrationSettings::validate() const {
  require(max_correspondence_distance_m > 0 && std::isfinite(max_correspondence_distance_m),
          "max_correspondence_distance_m", "a positive distance");
  require(max_iterations > 0, "max_iterations", "a positive count");
  require(transformation_epsilon >= 0, "transformation_epsilon", "a non-negative number");
  require(euclidean_fitness_epsilon >= 0, "euclidean_fitness_epsilon", "a non-negative number");
  require(normal_k >= 3, "normal_k", "at least 3 neighbours");
  require(gicp_covariance_k >= 3, "gicp_covariance_k", "at least 3 neighbours");
  require(ndt_resolution_m > 0, "ndt_resolution_m", "a positive cell size");
  require(ndt_step_size_m > 0, "ndt_step_size_m", "a positive step");
  require(min_inlier_ratio >= 0 && min_inlier_ratio <= 1, "min_inlier_ratio", "a ratio in [0, 1]");
  native.validate();
  convergence.validate();
}

RegistrationResult register_pair(Method method, const Cloud& source, const Cloud& target,
                                 const Eigen::Isometry3d& T_target_source_init, const RegistrationSettings& settings,
                                 NativeModelCache* native_models) {
  settings.validate();
  RegistrationResult result;
  result.T_target_source = T_target_source_init;
  const std::size_t min_points = static_cast<std::size_t>(std::max(settings.normal_k, settings.gicp_covariance_k)) + 1;
  if (source.size() < min_points || target.size() < min_points) {
    result.status = "too few points";
    return result;
  }

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  Eigen::Isometry3d T = T_target_source_init;
  try {
    if (is_native(method)) {
      const NativeObjective objective =
          method == Method::kGicpNative ? NativeObjective::kGicp : NativeObjective::kPointToPlane;
      const std::shared_ptr<const NativeModel> model =
          native_models ? native_models->model(objective, source, target, settings)
                        : std::make_shared<const NativeModel>(objective, to_points(source), to_points(target), settings);
      const NativeOutput run = align_native(*model, T_target_source_init, settings);
      T = run.T_target_source;
      result.iterations = run.iterations;
      result.hessian = run.hessian;
    } else {
      const detail::MethodOutput out = run_pcl_centred(method, source, target, T_target_source_init, settings, T);
      result.iterations = out.iterations;
      if (!is_finite_rigid(Eigen::Isometry3d(out.T_target_source.cast<double>())) || !T.matrix().allFinite()) {
        result.status = "non-finite or non-rigid transform";
        result.time_ms = elapsed_ms();
        return result;
      }
    }
  } catch (const std::exception& e) {
    result.status = std::string("failed: ") + e.what();
    result.time_ms = elapsed_ms();
    return result;
  }
  result.time_ms = elapsed_ms();
  result.T_target_source = T;

  pcl::KdTreeFLANN<Point> tree;
  tree.setInputCloud(pcl::make_shared<Cloud>(target));
  score(source, tree, T, settings.max_correspondence_distance_m, result);
  const bool at_cap = result.iterations >= settings.max_iterations;
  if (result.inlier_ratio < settings.min_inlier_ratio) {
    result.status = "too few inliers";
    result.converged = false;
  } else {
    result.converged = true;
    result.verdict = Verdict::kConverged;
    result.status = at_cap ? "converged (at iteration cap)" : "converged";
  }
  return result;
}

}  // namespace granary::registration
