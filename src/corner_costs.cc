#include "corner_costs.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "willmore/corner_angle.h"

namespace willmore {

bool CornerScalarCost::Evaluate(double const* const* parameters,
                                double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> o(parameters[0]), a(parameters[1]),
      b(parameters[2]);
  CornerAngleDerivative d;
  CornerAngleTermAndDerivative(o, a, b, singular_sin_threshold_, &d);
  residuals[0] = std::sqrt(2 * std::max(0.0, d.value));
  if (jacobians == nullptr) return true;
  const bool regular = !d.singular && residuals[0] > 0;
  const Eigen::Vector3d u = a - o, w = b - o;
  const Eigen::Vector3d ga =
      regular ? Eigen::Vector3d((d.arm_a_u * u + d.arm_a_w * w) / residuals[0])
              : Eigen::Vector3d::Zero();
  const Eigen::Vector3d gb =
      regular ? Eigen::Vector3d((d.arm_b_u * u + d.arm_b_w * w) / residuals[0])
              : Eigen::Vector3d::Zero();
  const Eigen::Vector3d blocks[3] = {-(ga + gb), ga, gb};
  for (int b = 0; b < 3; ++b) {
    if (jacobians[b] != nullptr) {
      Eigen::Map<Eigen::Vector3d> J(jacobians[b]);
      J = blocks[b];
    }
  }
  return true;
}

bool CornerChordCost::Evaluate(double const* const* parameters,
                               double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> o(parameters[0]), a(parameters[1]),
      b(parameters[2]);
  const Eigen::Vector3d u = a - o, w = b - o;
  const double lu = u.norm(), lw = w.norm();
  const Eigen::Vector3d U = u / lu, W = w / lw;
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = U + W;
  if (jacobians == nullptr) return true;
  const Eigen::Matrix3d dU =
      (Eigen::Matrix3d::Identity() - U * U.transpose()) / lu;
  const Eigen::Matrix3d dW =
      (Eigen::Matrix3d::Identity() - W * W.transpose()) / lw;
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Matrix3d blocks[3] = {-(dU + dW), dU, dW};
  for (int b = 0; b < 3; ++b) {
    if (jacobians[b] != nullptr) {
      Eigen::Map<RowMajor3> J(jacobians[b]);
      J = blocks[b];
    }
  }
  return true;
}

}  // namespace willmore
