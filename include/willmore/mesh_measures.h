// Simple measures of a mesh: what restoration and denoising checks compare.
#ifndef WILLMORE_MESH_MEASURES_H_
#define WILLMORE_MESH_MEASURES_H_

#include <Eigen/Core>
#include <array>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {

// Signed volume enclosed by a closed, consistently oriented mesh (positive
// for outward-facing triangles): the sum of the tetrahedra to the origin.
double EnclosedVolume(const Eigen::Matrix3Xd& positions,
                      const Eigen::Matrix3Xi& triangles);
double SurfaceArea(const Eigen::Matrix3Xd& positions,
                   const Eigen::Matrix3Xi& triangles);
double BoundingBoxDiagonal(const Eigen::Matrix3Xd& positions);

// Translates and scales `positions` about their centroid so that the
// centroid and the root-mean-square distance from it equal those of
// `reference`.  W is invariant under similarities, so this changes nothing
// but where the mesh sits and how large it is: solvers whose steps drift
// along those null directions (the preconditioned ones, on a mesh with
// nothing held) use it to keep the input's place and size.
void MatchCentroidAndSize(const Eigen::Matrix3Xd& reference,
                          Eigen::Matrix3Xd* positions);

// The shortest and the median length over the triangles' sides (an
// interior edge counts twice).  W sees circles, not lengths, so a minimiser
// can lower it by shrinking an edge to nothing; the command line compares
// these before and after to say when it did.
struct EdgeLengthSummary {
  double shortest = 0;
  double median = 0;
};
EdgeLengthSummary SummarizeEdgeLengths(const Eigen::Matrix3Xd& positions,
                                       const Eigen::Matrix3Xi& triangles);

// Unit area-weighted vertex normals (zero for a vertex in no triangle).
Eigen::Matrix3Xd VertexNormals(const Eigen::Matrix3Xd& positions,
                               const Eigen::Matrix3Xi& triangles);
// The same with face f's normal taken with the sign corner_signs[f][c]
// (+1 or -1) at its corner c: on faces that are not consistently oriented,
// the signs that orient each vertex's star on its own give its normal up to
// sign (tangential_relaxation.cc).
Eigen::Matrix3Xd VertexNormals(
    const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xi& triangles,
    const std::vector<std::array<double, 3>>& corner_signs);

// The smallest interior angle of the triangles, in radians (pi for none);
// with `fixed` (one entry a vertex), only over the triangles with a corner
// that is not fixed: what a solve over the free vertices can spoil.
double SmallestTriangleAngle(const Eigen::Matrix3Xd& positions,
                             const Eigen::Matrix3Xi& triangles,
                             const std::vector<char>& fixed = {});

// The angle between the normals of the triangles (a, b, c) and (b, a, d)
// across their common edge (a, b): 0 where they are coplanar, positive
// either way they bend.
double DihedralAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& d);

}  // namespace willmore

#endif  // WILLMORE_MESH_MEASURES_H_
