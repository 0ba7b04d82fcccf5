// The triangle mesh every algorithm of the library works on.
//
// Positions and triangles are stored column-wise so that vertex v is the
// contiguous block positions.col(v): a Ceres parameter block of size 3 points
// straight into it.
#ifndef WILLMORE_MESH_H_
#define WILLMORE_MESH_H_

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace willmore {

struct TriangleMesh {
  // Column v holds the position of vertex v.
  Eigen::Matrix3Xd positions;
  // Column f holds the three vertices of triangle f in counter-clockwise
  // order; all triangles are consistently oriented.
  Eigen::Matrix3Xi triangles;
  // Scalar per-vertex properties read from a PLY file (for example a
  // selection mask), indexed like the columns of `positions`.
  std::map<std::string, Eigen::VectorXd> vertex_properties;
  // Where each vertex and triangle came from in the file it was read from
  // (0-based; a polygon's triangles share its index), so that selections
  // written against the file still apply after unreferenced vertices were
  // dropped and polygons triangulated.  Empty for meshes made in memory.
  std::vector<int> file_vertex;
  std::vector<int> file_face;

  int num_vertices() const { return static_cast<int>(positions.cols()); }
  int num_triangles() const { return static_cast<int>(triangles.cols()); }
};

}  // namespace willmore

#endif  // WILLMORE_MESH_H_
