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

#include "willmore/corner_angle.h"
#include "willmore/willmore_energy.h"

namespace willmore {

Eigen::SparseMatrix<double> LinearizedOperator(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xd& positions);

// One diamond's 4 x 4 block of K (rows and columns in the cycle order
// k, j, l, i), weighted: block(s, t) = weight (C(s, t - 1) - C(s, t)) for
// the gradient coefficients C of DiamondAngleDerivative, since
// e_m = p_{m+1} - p_m.
Eigen::Matrix4d DiamondOperatorBlock(const Eigen::Matrix4d& coefficients,
                                     double weight);

// One corner term's 3 x 3 block of K, in the order (apex, a, b).
Eigen::Matrix3d CornerOperatorBlock(const CornerAngleDerivative& derivative,
                                    double weight);

}  // namespace willmore

#endif  // WILLMORE_LINEARIZED_OPERATOR_H_
