// Ceres cost functions for the free-boundary angle terms pi - theta
// (corner_angle.h), on the blocks (apex, a, b), with analytic Jacobians.
//
// CornerScalarCost: r = sqrt(2 (pi - theta)), as DiamondScalarCost.
// CornerChordCost:  r = U + W for the unit arms U, W, with
//   |r|^2 = 2 + 2 cos theta = 4 sin^2((pi - theta) / 2); with ChordLoss the
//   cost is pi - theta, as for DiamondChordCost.
#ifndef WILLMORE_CORNER_COSTS_H_
#define WILLMORE_CORNER_COSTS_H_

#include <ceres/sized_cost_function.h>

#include "willmore/diamond_angle.h"

namespace willmore {

class CornerScalarCost : public ceres::SizedCostFunction<1, 3, 3, 3> {
 public:
  explicit CornerScalarCost(
      double singular_sin_threshold = kDefaultSingularSinBeta)
      : singular_sin_threshold_(singular_sin_threshold) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double singular_sin_threshold_;
};

class CornerChordCost : public ceres::SizedCostFunction<3, 3, 3, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
};

}  // namespace willmore

#endif  // WILLMORE_CORNER_COSTS_H_
