// The proximal term of a backward-Euler step: |x - x_t|^2 / (2 dt).
//
// r = (x - target) / sqrt(dt) for one vertex.  Target and dt are read
// through pointers at every evaluation, so one ceres::Problem serves every
// step of a flow: move the target and change dt between solves.
#ifndef WILLMORE_PROXIMAL_COST_H_
#define WILLMORE_PROXIMAL_COST_H_

#include <ceres/sized_cost_function.h>

#include <cmath>

namespace willmore {

class ProximalCost : public ceres::SizedCostFunction<3, 3> {
 public:
  ProximalCost(const double* target, const double* dt)
      : target_(target), dt_(dt) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double scale = 1 / std::sqrt(*dt_);
    for (int c = 0; c < 3; ++c)
      residuals[c] = scale * (parameters[0][c] - target_[c]);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < 9; ++i) jacobians[0][i] = (i % 4 == 0) ? scale : 0;
    }
    return true;
  }

 private:
  const double* target_;
  const double* dt_;
};

}  // namespace willmore

#endif  // WILLMORE_PROXIMAL_COST_H_
