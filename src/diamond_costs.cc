#include "diamond_costs.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace willmore {
namespace {

// A quaternion (w, v) and its product.
struct Quaternion {
  double w;
  Eigen::Vector3d v;
};

Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.v.dot(b.v), a.w * b.v + b.w * a.v + a.v.cross(b.v)};
}

}  // namespace

bool DiamondScalarCost::Evaluate(double const* const* parameters,
                                 double* residuals, double** jacobians) const {
  Eigen::Vector3d p[4];
  for (int m = 0; m < 4; ++m)
    p[m] = Eigen::Map<const Eigen::Vector3d>(parameters[m]);
  const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
  double beta;
  Eigen::Vector3d gradient[4];
  const bool regular =
      DiamondAngleAndGradient(points, singular_sin_threshold_, &beta, gradient);
  residuals[0] = std::sqrt(2 * beta);
  if (jacobians == nullptr) return true;
  for (int m = 0; m < 4; ++m) {
    if (jacobians[m] == nullptr) continue;
    Eigen::Map<Eigen::Vector3d> J(jacobians[m]);
    if (regular && residuals[0] > 0) {
      J = gradient[m] / residuals[0];
    } else {
      J.setZero();
    }
  }
  return true;
}

bool DiamondChordCost::Evaluate(double const* const* parameters,
                                double* residuals, double** jacobians) const {
  Eigen::Vector3d p[4], unit[4];
  double length[4];
  for (int m = 0; m < 4; ++m)
    p[m] = Eigen::Map<const Eigen::Vector3d>(parameters[m]);
  for (int m = 0; m < 4; ++m) {
    const Eigen::Vector3d e = p[(m + 1) % 4] - p[m];
    length[m] = e.norm();
    unit[m] = e / length[m];
  }
  const Quaternion U[4] = {
      {0, unit[0]}, {0, unit[1]}, {0, unit[2]}, {0, unit[3]}};
  // prefix[m] = U_0 ... U_{m-1}, suffix[m] = U_{m+1} ... U_3.
  Quaternion prefix[4], suffix[4];
  prefix[0] = {1, Eigen::Vector3d::Zero()};
  for (int m = 1; m < 4; ++m) prefix[m] = prefix[m - 1] * U[m - 1];
  suffix[3] = {1, Eigen::Vector3d::Zero()};
  for (int m = 2; m >= 0; --m) suffix[m] = U[m + 1] * suffix[m + 1];
  const Quaternion Q = prefix[3] * U[3];
  residuals[0] = 1 + Q.w;
  residuals[1] = Q.v[0];
  residuals[2] = Q.v[1];
  residuals[3] = Q.v[2];
  if (jacobians == nullptr) return true;

  // dQ/de_m = (dQ/dU_m) (I - U_m U_m^T) / |e_m|, where dQ/dU_m applied to a
  // direction t is prefix[m] (0, t) suffix[m].
  Eigen::Matrix<double, 4, 3> dQ_de[4];
  for (int m = 0; m < 4; ++m) {
    Eigen::Matrix<double, 4, 3> dQ_dU;
    for (int c = 0; c < 3; ++c) {
      const Quaternion t =
          prefix[m] * Quaternion{0, Eigen::Vector3d::Unit(c)} * suffix[m];
      dQ_dU.col(c) << t.w, t.v;
    }
    const Eigen::Matrix3d projector =
        (Eigen::Matrix3d::Identity() - unit[m] * unit[m].transpose()) /
        length[m];
    dQ_de[m] = dQ_dU * projector;
  }
  // e_m = p_{m+1} - p_m, so point t gains dQ_de[t - 1] and loses dQ_de[t].
  for (int t = 0; t < 4; ++t) {
    if (jacobians[t] == nullptr) continue;
    Eigen::Map<Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> J(jacobians[t]);
    J = dQ_de[(t + 3) % 4] - dQ_de[t];
  }
  return true;
}

}  // namespace willmore
