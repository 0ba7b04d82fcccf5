// The angle at a corner between two edges, and its gradient.
//
// The free-boundary energy closes every boundary loop with a vertex at
// infinity.  Circles through infinity are lines, so the diamonds that touch
// it measure angles between edges:
//   beta2 = pi - (angle of the triangle opposite a boundary edge),
//   beta3 = pi - (angle at a boundary vertex between its boundary edges).
// Both are "pi minus the angle at apex o between the arms u = p_a - p_o and
// w = p_b - p_o", with theta = atan2(|u x w|, <u, w>) in [0, pi] and
//
//   d theta / d p_a = -(w - <u,w>/|u|^2 u) / |u x w|,
//   d theta / d p_b = -(u - <u,w>/|w|^2 w) / |u x w|,
//   d theta / d p_o = -(d theta / d p_a + d theta / d p_b).
//
// Like the diamond gradient, these are combinations of the arms with scalar
// coefficients, which the linearised operator freezes.  Where
// sin theta = |u x w|/(|u||w|) is below the singular threshold the gradient
// is taken as zero, as for diamonds.
#ifndef WILLMORE_CORNER_ANGLE_H_
#define WILLMORE_CORNER_ANGLE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace willmore {

struct CornerAngleDerivative {
  // The term's value, pi - theta.
  double value = 0;
  double sin_theta = 0;
  bool singular = false;
  // grad_{p_a} value = arm_a_u u + arm_a_w w, grad_{p_b} value =
  // arm_b_u u + arm_b_w w, and grad_{p_o} value = -(both).
  double arm_a_u = 0, arm_a_w = 0, arm_b_u = 0, arm_b_w = 0;
};

// pi - theta for the apex o and arms towards a and b.
inline double CornerAngleTerm(const Eigen::Vector3d& o,
                              const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - o, w = b - o;
  return M_PI - std::atan2(u.cross(w).norm(), u.dot(w));
}

inline void CornerAngleTermAndDerivative(const Eigen::Vector3d& o,
                                         const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b,
                                         double singular_sin_threshold,
                                         CornerAngleDerivative* out) {
  const Eigen::Vector3d u = a - o, w = b - o;
  const double cross = u.cross(w).norm();
  const double dot = u.dot(w);
  const double uu = u.squaredNorm(), ww = w.squaredNorm();
  out->value = M_PI - std::atan2(cross, dot);
  out->sin_theta = cross / std::sqrt(uu * ww);
  out->singular = !(out->sin_theta >= singular_sin_threshold);
  if (out->singular) {
    out->arm_a_u = out->arm_a_w = out->arm_b_u = out->arm_b_w = 0;
    return;
  }
  // The value is pi - theta: the signs of d theta flip.
  const double inverse_cross = 1.0 / cross;
  out->arm_a_u = -dot / uu * inverse_cross;
  out->arm_a_w = inverse_cross;
  out->arm_b_u = inverse_cross;
  out->arm_b_w = -dot / ww * inverse_cross;
}

}  // namespace willmore

#endif  // WILLMORE_CORNER_ANGLE_H_
