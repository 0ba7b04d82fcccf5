// Distances between a mesh and a reference surface, for judging a hole fill
// or a restoration against ground truth.
#ifndef WILLMORE_MESH_DISTANCE_H_
#define WILLMORE_MESH_DISTANCE_H_

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {

// The Euclidean distance from p to the closed triangle (a, b, c)
// (Ericson, "Real-Time Collision Detection", Section 5.1.5).
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);

// The distance from each point to the surface of `reference` (the nearest of
// its triangles), through a uniform grid of the triangles' bounding boxes.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const TriangleMesh& reference);
  double operator()(const Eigen::Vector3d& p) const;

 private:
  const TriangleMesh& reference_;
  Eigen::Vector3d origin_;
  double cell_ = 1;
  Eigen::Vector3i size_;
  std::vector<std::vector<int>> cells_;
};

// The triangles of `filled` that are not triangles of `original`, compared
// by the positions of their corners (so that the two meshes may number their
// vertices differently): the patches a hole filler added.
std::vector<int> AddedTriangles(const TriangleMesh& filled,
                                const TriangleMesh& original);

struct DistanceStatistics {
  int samples = 0;
  double mean = 0;
  double max = 0;
  Eigen::Vector3d farthest = Eigen::Vector3d::Zero();  // where max is met
};

// Distances to `reference` (a SurfaceDistance, or any distance function)
// of the corners and centroids of the listed
// triangles of `mesh`.
DistanceStatistics TriangleDistances(
    const TriangleMesh& mesh, const std::vector<int>& triangles,
    const std::function<double(const Eigen::Vector3d&)>& reference);

}  // namespace willmore

#endif  // WILLMORE_MESH_DISTANCE_H_
