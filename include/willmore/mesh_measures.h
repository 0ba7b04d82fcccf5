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

}  // namespace willmore

#endif  // WILLMORE_MESH_MEASURES_H_
