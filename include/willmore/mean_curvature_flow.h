// Implicit mean-curvature flow (Desbrun, Meyer, Schroeder and Barr,
// "Implicit fairing of irregular meshes", SIGGRAPH 1999), the classical
// smoother that Willmore flow is compared against: it removes noise but
// shrinks the surface, where Willmore flow keeps the volume (a round sphere
// is Willmore-stationary, while mean-curvature flow shrinks it to a point).
#ifndef WILLMORE_MEAN_CURVATURE_FLOW_H_
#define WILLMORE_MEAN_CURVATURE_FLOW_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {

// The cotan Laplacian L (symmetric, negative semi-definite: (L x)_v =
// sum_w (cot alpha + cot beta) / 2 (x_w - x_v)) and the barycentric
// lumped mass (a third of the area of the triangles at each vertex).
Eigen::SparseMatrix<double> CotanLaplacian(const Eigen::Matrix3Xd& positions,
                                           const Eigen::Matrix3Xi& triangles);
Eigen::VectorXd LumpedMass(const Eigen::Matrix3Xd& positions,
                           const Eigen::Matrix3Xi& triangles);

// One backward-Euler step (M - dt L) x' = M x, with L and M at the current
// positions; vertices with fixed[v] != 0 (fixed may be empty) stay.
// Returns false if the solve failed.
bool ImplicitMeanCurvatureStep(const Eigen::Matrix3Xi& triangles, double dt,
                               const std::vector<char>& fixed,
                               Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_MEAN_CURVATURE_FLOW_H_
