// Simple measures of a mesh: what restoration and denoising checks compare.
#ifndef WILLMORE_MESH_MEASURES_H_
#define WILLMORE_MESH_MEASURES_H_

#include <Eigen/Core>

#include "willmore/mesh.h"

namespace willmore {

// Signed volume enclosed by a closed, consistently oriented mesh (positive
// for outward-facing triangles): the sum of the tetrahedra to the origin.
double EnclosedVolume(const Eigen::Matrix3Xd& positions,
                      const Eigen::Matrix3Xi& triangles);
double SurfaceArea(const Eigen::Matrix3Xd& positions,
                   const Eigen::Matrix3Xi& triangles);
double BoundingBoxDiagonal(const Eigen::Matrix3Xd& positions);

// The angle between the normals of the triangles (a, b, c) and (b, a, d)
// across their common edge (a, b): 0 where they are coplanar, positive
// either way they bend.
double DihedralAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& d);

}  // namespace willmore

#endif  // WILLMORE_MESH_MEASURES_H_
