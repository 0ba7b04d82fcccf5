// The linearised Willmore operator K of the paper's semi-implicit scheme.
//
// Equation (1) writes each gradient as a combination of edge vectors
// (differences of positions) with scalar coefficients.  Freezing those
// coefficients at the current positions X gives a sparse n x n matrix K,
// the same for x, y and z, with
//
//   K X = grad W   (row by row, X the n x 3 matrix of positions),
//   K 1 = 0        (every row is a combination of differences).
//
// The semi-implicit step solves (I/dt + K) dX = -grad W.
//
// Symmetry.  The gradient at a diamond corner could be written with many
// coefficient sets (a + b + c + d = 0 leaves one free parameter per row);
// Equation (1) picks one, and with it each diamond's 4 x 4 block comes out
// symmetric with zero column sums (measured to 1e-16 on random diamonds,
// tests/linearized_operator_test.cc).  So K = K^T up to roundoff, although
// K is not positive semi-definite in general.
#ifndef WILLMORE_LINEARIZED_OPERATOR_H_
#define WILLMORE_LINEARIZED_OPERATOR_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "willmore/willmore_energy.h"

namespace willmore {

Eigen::SparseMatrix<double> LinearizedOperator(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xd& positions);

}  // namespace willmore

#endif  // WILLMORE_LINEARIZED_OPERATOR_H_
