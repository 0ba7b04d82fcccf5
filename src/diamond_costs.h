// Ceres cost functions for one diamond's beta, with analytic Jacobians.
//
// Both take the four points of the cycle (k, j, l, i) as 3-blocks, and both
// have Ceres cost (1/2) rho(|r|^2) = beta (with the loss named below), so
// that the Problem's cost plus a known constant is the Willmore energy.
//
// DiamondScalarCost: the paper's form.  r = sqrt(2 beta), dr = grad beta / r,
//   with the gradient of Equation (1) and the f1 permutations; a diamond with
//   |sin beta| below the singular threshold has zero Jacobian.  No loss.
//   Its Gauss-Newton model has rank one and a cone at beta = 0.
//
// DiamondChordCost: a smooth 4-vector residual.  With the unit edge vectors
//   read as imaginary quaternions, Q = A B C D is a unit quaternion with
//   Re Q = -cos beta and |Im Q| = sin beta, and r = Q + 1 = (1 + Re Q, Im Q)
//   has |r|^2 = 4 sin^2(beta / 2).  Use it with ChordLoss (chord_loss.h).
//   It is smooth everywhere, beta = 0 included.
#ifndef WILLMORE_DIAMOND_COSTS_H_
#define WILLMORE_DIAMOND_COSTS_H_

#include <ceres/sized_cost_function.h>

#include "willmore/diamond_angle.h"

namespace willmore {

class DiamondScalarCost : public ceres::SizedCostFunction<1, 3, 3, 3, 3> {
 public:
  explicit DiamondScalarCost(
      double singular_sin_threshold = kDefaultSingularSinBeta)
      : singular_sin_threshold_(singular_sin_threshold) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double singular_sin_threshold_;
};

class DiamondChordCost : public ceres::SizedCostFunction<4, 3, 3, 3, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
};

}  // namespace willmore

#endif  // WILLMORE_DIAMOND_COSTS_H_
