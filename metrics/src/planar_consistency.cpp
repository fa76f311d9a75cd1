#include "granary/metrics/planar_consistency.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include "granary/core/units.hpp"

namespace granary::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Fit {
  FittedPlane plane;
  std::vector<int> inliers;
};

std::optional<Fit> ransac(const registration::Cloud& cloud, const std::vector<int>& indices,
                          const PlanarConsistencySettings& s) {
  if (indices.size() < std::max<std::size_t>(s.min_plane_points, 3)) return std::nullopt;
  // The default (non-random) SACSegmentation seeds its sampler with a fixed value: repeatable.
  pcl::SACSegmentation<registration::Point> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(s.ransac_distance_m);
  seg.setMaxIterations(s.ransac_max_iterations);
  seg.setInputCloud(pcl::make_shared<registration::Cloud>(cloud));
  seg.setIndices(pcl::make_shared<pcl::Indices>(indices.begin(), indices.end()));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (coefficients.values.size() != 4 || inliers.indices.size() < s.min_plane_points) return std::nullopt;
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  const double norm = n.norm();
  if (!(norm > 0.0) || !std::isfinite(coefficients.values[3])) return std::nullopt;
  Fit fit;
  fit.plane.normal = n / norm;
  fit.plane.offset = coefficients.values[3] / norm;
  fit.inliers.assign(inliers.indices.begin(), inliers.indices.end());
  std::sort(fit.inliers.begin(), fit.inliers.end());
  fit.plane.inliers = fit.inliers.size();
  for (int i : fit.inliers) fit.plane.centroid += cloud[i].getVector3fMap().cast<double>();
  fit.plane.centroid /= static_cast<double>(fit.inliers.size());
  return fit;
}

std::string orientation_label(const Eigen::Vector3d& normal) {
  const double vertical = std::abs(normal.z());
  if (vertical > std::cos(10.0 * core::kPi / 180.0)) return "horizontal";
  if (vertical < std::sin(10.0 * core::kPi / 180.0)) return "vertical";
  return "inclined";
}

PlaneConsistency compare(const registration::Cloud& source, const Fit& s, const registration::Cloud& target,
                         const Fit& t) {
  PlaneConsistency c;
  c.source = s.plane;
  c.target = t.plane;
  c.normal_angle_rad = normal_angle_rad(s.plane.normal, t.plane.normal);
  c.source_to_target_distance_m = mean_distance_to_plane(source, s.inliers, t.plane.normal, t.plane.offset);
  c.target_to_source_distance_m = mean_distance_to_plane(target, t.inliers, s.plane.normal, s.plane.offset);
  c.source_truth_angle_rad = c.source_truth_offset_m = kNaN;
  c.target_truth_angle_rad = c.target_truth_offset_m = kNaN;
  return c;
}

// The paper's planes first: wall, floor (grain), equipment.
int label_rank(const std::string& label) {
  static const char* order[] = {"wall", "grain", "equipment", "column", "roof"};
  for (int i = 0; i < 5; ++i) {
    if (label == order[i]) return i;
  }
  return 5;
}

std::vector<int> all_indices(const registration::Cloud& cloud) {
  std::vector<int> out(cloud.size());
  std::iota(out.begin(), out.end(), 0);
  return out;
}

}  // namespace

std::optional<FittedPlane> fit_plane(const registration::Cloud& cloud, const std::vector<int>& indices,
                                     const PlanarConsistencySettings& settings) {
  const auto fit = ransac(cloud, indices.empty() ? all_indices(cloud) : indices, settings);
  if (!fit) return std::nullopt;
  return fit->plane;
}

double mean_distance_to_plane(const registration::Cloud& cloud, const std::vector<int>& indices,
                              const Eigen::Vector3d& normal, double offset) {
  if (indices.empty()) return kNaN;
  double sum = 0.0;
  for (int i : indices) sum += std::abs(normal.dot(cloud[i].getVector3fMap().cast<double>()) + offset);
  return sum / static_cast<double>(indices.size());
}

double normal_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of |a x b| and |a . b|: accurate for the small angles that matter here.
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

std::vector<PlaneConsistency> planar_consistency_ransac(const registration::Cloud& source,
                                                        const registration::Cloud& target,
                                                        const PlanarConsistencySettings& s,
                                                        const std::vector<std::string>& target_labels) {
  std::vector<PlaneConsistency> out;
  if (source.empty() || target.empty()) return out;
  std::vector<int> remaining = all_indices(target);
  const double max_angle = s.max_normal_angle_deg * core::kPi / 180.0;
  for (int extracted = 0; extracted < s.max_planes; ++extracted) {
    const auto t = ransac(target, remaining, s);
    if (!t) break;
    std::vector<int> rest;
    std::set_difference(remaining.begin(), remaining.end(), t->inliers.begin(), t->inliers.end(),
                        std::back_inserter(rest));
    remaining.swap(rest);

    // The source's points on this surface: near the plane and near its target inliers.
    auto inlier_cloud =
        pcl::make_shared<registration::Cloud>(target, pcl::Indices(t->inliers.begin(), t->inliers.end()));
    pcl::KdTreeFLANN<registration::Point> tree;
    tree.setInputCloud(inlier_cloud);
    std::vector<int> nearest(1);
    std::vector<float> sq_distance(1);
    std::vector<int> candidates;
    const double max_sq = s.association_radius_m * s.association_radius_m;
    for (std::size_t i = 0; i < source.size(); ++i) {
      const Eigen::Vector3d p = source[i].getVector3fMap().cast<double>();
      if (std::abs(t->plane.normal.dot(p) + t->plane.offset) > s.association_distance_m) continue;
      if (tree.nearestKSearch(source[i], 1, nearest, sq_distance) < 1 || sq_distance[0] > max_sq) continue;
      candidates.push_back(static_cast<int>(i));
    }
    const auto src = ransac(source, candidates, s);
    if (!src || normal_angle_rad(src->plane.normal, t->plane.normal) > max_angle) continue;

    PlaneConsistency c = compare(source, *src, target, *t);
    c.found_by = "ransac";
    c.label = orientation_label(t->plane.normal);
    if (target_labels.size() == target.size()) {
      std::map<std::string, std::size_t> votes;
      for (int i : t->inliers) ++votes[target_labels[i]];
      c.label = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
                  return a.second < b.second;
                })->first;
    }
    out.push_back(c);
  }
  return out;
}

std::vector<PlaneConsistency> planar_consistency_truth(const registration::Cloud& source,
                                                       const std::vector<std::int32_t>& source_plane_ids,
                                                       const registration::Cloud& target,
                                                       const std::vector<std::int32_t>& target_plane_ids,
                                                       const std::map<int, TruthPlane>& truth_planes,
                                                       const PlanarConsistencySettings& s) {
  std::vector<PlaneConsistency> out;
  if (source_plane_ids.size() != source.size() || target_plane_ids.size() != target.size()) return out;
  std::map<int, std::vector<int>> source_points;
  std::map<int, std::vector<int>> target_points;
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (truth_planes.count(source_plane_ids[i])) source_points[source_plane_ids[i]].push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (truth_planes.count(target_plane_ids[i])) target_points[target_plane_ids[i]].push_back(static_cast<int>(i));
  }
  // Per label, the planes best seen by both (the fewer of the two point counts), largest first.
  std::map<std::string, std::vector<std::pair<std::size_t, int>>> by_label;
  for (const auto& [id, points] : source_points) {
    const auto t = target_points.find(id);
    if (t == target_points.end()) continue;
    const std::size_t seen = std::min(points.size(), t->second.size());
    if (seen < s.min_plane_points) continue;
    by_label[truth_planes.at(id).label].emplace_back(seen, id);
  }
  for (auto& [label, planes] : by_label) {
    std::sort(planes.begin(), planes.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    int taken = 0;
    for (const auto& [seen, id] : planes) {
      if (taken >= s.planes_per_class) break;
      const auto src = ransac(source, source_points[id], s);
      const auto tgt = ransac(target, target_points[id], s);
      if (!src || !tgt) continue;
      PlaneConsistency c = compare(source, *src, target, *tgt);
      const TruthPlane& truth = truth_planes.at(id);
      c.found_by = "truth";
      c.label = label;
      c.truth_plane_id = id;
      c.source_truth_angle_rad = normal_angle_rad(src->plane.normal, truth.normal);
      c.source_truth_offset_m = std::abs(truth.normal.dot(src->plane.centroid) + truth.offset);
      c.target_truth_angle_rad = normal_angle_rad(tgt->plane.normal, truth.normal);
      c.target_truth_offset_m = std::abs(truth.normal.dot(tgt->plane.centroid) + truth.offset);
      out.push_back(c);
      ++taken;
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PlaneConsistency& a, const PlaneConsistency& b) {
    return label_rank(a.label) < label_rank(b.label);
  });
  return out;
}

}  // namespace granary::metrics
