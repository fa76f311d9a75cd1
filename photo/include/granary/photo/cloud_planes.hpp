// Local planes of the reference cloud: the nearest cloud points of an object point and the plane
// fitted to them (centroid, normal, direction vectors), as step 2-3 of the paper's loop.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace granary::photo {

struct LocalPlane {
  bool valid = false;  // enough neighbours, close enough, flat enough
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d directions[2];  // the plane's direction vectors
  double rms_m = 0.0;             // of the fitted points about the plane
  double radius_m = 0.0;          // of the farthest neighbour from the query
  double span_m = 0.0;            // RMS spread along the narrower direction vector

  double distance(const Eigen::Vector3d& p) const { return normal.dot(p - centroid); }
};

struct PlaneFitSettings {
  int neighbours = 20;
  double max_radius_m = 0.1;  // the farthest neighbour may be this far from the query
  double max_rms_m = 0.01;    // a patch rougher than this is not a plane (an edge, a corner)
  // The patch's narrower in-plane spread must reach this: neighbours along one scan line (a
  // spinning LiDAR's ring) span a line and the range noise, and their "normal" is perpendicular
  // to the beams, not to the surface. 0: no such test.
  double min_span_m = 0.0;
};

class CloudPlanes {
 public:
  explicit CloudPlanes(std::vector<Eigen::Vector3d> cloud);
  ~CloudPlanes();
  CloudPlanes(const CloudPlanes&) = delete;
  CloudPlanes& operator=(const CloudPlanes&) = delete;

  LocalPlane fit(const Eigen::Vector3d& query, const PlaneFitSettings& settings) const;
  std::size_t size() const { return cloud_.size(); }

 private:
  struct Index;
  std::vector<Eigen::Vector3d> cloud_;
  std::unique_ptr<Index> index_;
};

// The angle between two planes' normals, radians in [0, pi/2] (a normal's sign carries nothing).
double normal_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace granary::photo
