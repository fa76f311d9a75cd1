#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include "method_impl.hpp"

namespace granary::registration::detail {
namespace {

pcl::PointCloud<pcl::PointNormal>::Ptr with_normals(const Cloud::Ptr& cloud, int k) {
  pcl::NormalEstimation<Point, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<Point>>());
  estimation.setKSearch(k);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  pcl::concatenateFields(*cloud, normals, *out);
  // Points whose neighbourhood gave no normal would poison the linear solve.
  auto finite = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  finite->reserve(out->size());
  for (const auto& p : *out) {
    if (std::isfinite(p.normal_x) && std::isfinite(p.normal_y) && std::isfinite(p.normal_z)) {
      finite->push_back(p);
    }
  }
  return finite;
}

}  // namespace

MethodOutput align_point_to_plane_icp(const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& init,
                                      const RegistrationSettings& s) {
  const auto source_n = with_normals(source, s.normal_k);
  const auto target_n = with_normals(target, s.normal_k);
  using Icp = pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal>;
  return align_correspondences<Icp>(source_n, target_n, init, s, [&](Icp& icp) {
    icp.setUseReciprocalCorrespondences(s.reciprocal_correspondences);
  });
}

}  // namespace granary::registration::detail
