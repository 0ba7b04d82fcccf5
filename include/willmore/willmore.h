// The library's entry point for callers who hold a mesh as matrices, as
// libigl does: V is n x 3 doubles (one vertex a row), F is m x 3 ints (one
// triangle a row, 0-based, counter-clockwise seen from outside).
//
//   #include <willmore/willmore.h>
//   Eigen::MatrixXd G;
//   const double W = willmore::Energy(V, F, &G);
//
// Invalid input throws willmore::InputError (polygon_soup.h) with a
// one-line message, as the command line prints it.
#ifndef WILLMORE_WILLMORE_H_
#define WILLMORE_WILLMORE_H_

#include <Eigen/Core>

#include "willmore/mesh.h"
#include "willmore/polygon_soup.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// The mesh of V and F, checked like every file the library reads (finite
// coordinates, indices in range, manifold, consistently oriented).
TriangleMesh MeshFromMatrices(const Eigen::MatrixXd& V,
                              const Eigen::MatrixXi& F);

// The discrete Willmore energy W of (V, F) (Bobenko and Schroeder 2005;
// W_bobenko = W / 2), under `options`' boundary convention for open
// meshes.  With `gradient`, also dW/dV as an n x 3 matrix.
double Energy(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
              Eigen::MatrixXd* gradient = nullptr,
              const EnergyOptions& options = {});

}  // namespace willmore

#endif  // WILLMORE_WILLMORE_H_
