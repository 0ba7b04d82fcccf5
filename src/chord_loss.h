// The loss that turns a chord residual back into an angle.
//
// The chord forms of the energy terms (diamond_costs.h, corner_costs.h) use
// a residual r whose squared norm is s = |r|^2 = 4 sin^2(angle / 2).  With
//
//   rho(s) = 4 asin(sqrt(s) / 2),    (1/2) rho(|r|^2) = angle  exactly,
//
// Ceres' cost of such a residual block is the angle itself.  rho'(s) =
// 2 / sqrt(s (4 - s)) is infinite at s = 0 (angle 0) and s = 4 (angle pi);
// Ceres 2.1 reports a NaN gradient as convergence, so within a guard of
// either end the loss continues as the quadratic that matches rho and rho'
// at the guard and is exact at the end itself (rho(0) = 0, rho(4) = 2 pi;
// rho(s) = 2 pi - rho(4 - s) by symmetry).  Guards: the angle 1e-8 at the
// lower end, where the cost is the angle to roundoff above it and within
// 0.32e-8 of it below; pi - 1e-6 at the upper end, where the chord is flat
// (4 - s = O(delta^2)) and s in double cannot resolve the angle better.
#ifndef WILLMORE_CHORD_LOSS_H_
#define WILLMORE_CHORD_LOSS_H_

#include <ceres/loss_function.h>

namespace willmore {

class ChordLoss : public ceres::LossFunction {
 public:
  // Guard angles at both ends (radians).
  explicit ChordLoss(double lower_guard_angle = 1e-8,
                     double upper_guard_angle = 1e-6);
  void Evaluate(double s, double rho[3]) const override;

 private:
  double lower_s_;  // 4 sin^2(lower_guard / 2)
  double upper_s_;  // 4 - s at the upper guard: 4 sin^2(upper_guard / 2)
};

}  // namespace willmore

#endif  // WILLMORE_CHORD_LOSS_H_
