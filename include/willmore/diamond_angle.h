// The circumcircle angle beta of a diamond and its exact derivatives
// (Bobenko and Schroeder, "Discrete Willmore Flow", SGP 2005, Section 3).
//
// A diamond is the cycle of four points p0 p1 p2 p3 = (k, j, l, i) around
// an interior edge (i, j).  Its edge vectors are e_m = p_{m+1} - p_m
// (indices mod 4), i.e. a, b, c, d of the paper, with unit vectors
// A, B, C, D.  beta in [0, pi] is the angle between the circumcircles of
// the triangles (i, j, l) and (j, i, k):
//
//   cos beta = <A,C><B,D> - <A,B><C,D> - <B,C><D,A>.
//
// Accuracy.  acos of that expression loses half the digits near beta = 0,
// where the energy's minima live.  Read the unit edge vectors as imaginary
// quaternions instead: Q = A B C D is a unit quaternion with
// Re Q = -cos beta and |Im Q| = sin beta >= 0, so
// beta = atan2(|Im Q|, -Re Q) is accurate to roundoff over all of [0, pi].
//
// Derivatives.  beta is invariant under cyclic shifts and reflections of
// the cycle, so one function f1 gives the gradient at every corner:
// beta_,k = f1(k,j,l,i), beta_,j = f1(j,l,i,k), beta_,l = f1(l,i,k,j),
// beta_,i = f1(i,k,j,l).  The paper's Equation (1) writes f1 as
//
//   -sin(beta) beta_,k = (cos beta/|a|^2 - <B,C>/(|a||d|)) a
//                        + (<A,C>/(|b||d|) + <C,D>/(|b||a|)) b
//                        - (<A,B>/(|c||d|) + <B,D>/(|c||a|)) c
//                        - (cos beta/|d|^2 - <B,C>/(|a||d|)) d,
//
// and shifting the cycle by s shifts (a, b, c, d) to (e_s, ..., e_{s+3}).
// The gradient at p_s is therefore a combination of the four edge vectors
// with scalar coefficients; frozen, they are the rows of the linearised
// operator K of the semi-implicit scheme (linearized_operator.h).
//
// Where |sin beta| is below a threshold the circles (nearly) touch, beta has
// a cone point there, and the gradient of that diamond is taken as zero.
#ifndef WILLMORE_DIAMOND_ANGLE_H_
#define WILLMORE_DIAMOND_ANGLE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace willmore {

// The default threshold on |sin beta| below which a diamond's gradient is
// taken as zero.
constexpr double kDefaultSingularSinBeta = 1e-6;

struct DiamondAngleDerivative {
  double beta = 0;
  double cos_beta = 1;
  double sin_beta = 0;
  // True when |sin beta| < threshold; the coefficients are then zero.
  bool singular = false;
  // grad_{p_s} beta = sum_m coefficients(s, m) e_m.
  Eigen::Matrix4d coefficients = Eigen::Matrix4d::Zero();
};

namespace internal {

// Product of the imaginary quaternions u and v: (-<u,v>, u x v).
inline void ImaginaryProduct(const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                             double* real, Eigen::Vector3d* imaginary) {
  *real = -u.dot(v);
  *imaginary = u.cross(v);
}

// Q = (A B)(C D); returns (Re Q, |Im Q|).
inline void DiamondQuaternion(const Eigen::Vector3d unit[4], double* real,
                              double* imaginary_norm) {
  double r1, r2;
  Eigen::Vector3d i1, i2;
  ImaginaryProduct(unit[0], unit[1], &r1, &i1);
  ImaginaryProduct(unit[2], unit[3], &r2, &i2);
  *real = r1 * r2 - i1.dot(i2);
  *imaginary_norm = (r1 * i2 + r2 * i1 + i1.cross(i2)).norm();
}

}  // namespace internal

// beta of the diamond p0 p1 p2 p3 = (k, j, l, i).
inline double DiamondAngle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& p2,
                           const Eigen::Vector3d& p3) {
  const Eigen::Vector3d unit[4] = {
      (p1 - p0).normalized(), (p2 - p1).normalized(), (p3 - p2).normalized(),
      (p0 - p3).normalized()};
  double real, imaginary_norm;
  internal::DiamondQuaternion(unit, &real, &imaginary_norm);
  return std::atan2(imaginary_norm, -real);
}

// beta and the coefficients of its gradient, by Equation (1) and the f1
// permutations.  `p` holds the cycle (k, j, l, i).
inline void DiamondAngleAndDerivative(const Eigen::Vector3d* const p[4],
                                      double singular_sin_threshold,
                                      DiamondAngleDerivative* out) {
  Eigen::Vector3d unit[4];
  double length[4];
  for (int m = 0; m < 4; ++m) {
    const Eigen::Vector3d e = *p[(m + 1) % 4] - *p[m];
    length[m] = e.norm();
    unit[m] = e / length[m];
  }
  double real, imaginary_norm;
  internal::DiamondQuaternion(unit, &real, &imaginary_norm);
  out->cos_beta = -real;
  out->sin_beta = imaginary_norm;
  out->beta = std::atan2(imaginary_norm, -real);
  out->singular = !(imaginary_norm >= singular_sin_threshold);
  if (out->singular) {
    out->coefficients.setZero();
    return;
  }
  // dot(m, n) = <E_m, E_n>, inverse lengths.
  double dot[4][4];
  for (int m = 0; m < 4; ++m) {
    for (int n = m + 1; n < 4; ++n)
      dot[m][n] = dot[n][m] = unit[m].dot(unit[n]);
  }
  double inverse_length[4];
  for (int m = 0; m < 4; ++m) inverse_length[m] = 1.0 / length[m];
  const double c = out->cos_beta;
  const double minus_inverse_sin = -1.0 / imaginary_norm;
  for (int s = 0; s < 4; ++s) {
    // The cycle shifted by s: a' = e_s, b' = e_{s+1}, c' = e_{s+2}, d' =
    // e_{s+3}.
    const int a = s, b = (s + 1) % 4, cc = (s + 2) % 4, d = (s + 3) % 4;
    const double bc_over_ad =
        dot[b][cc] * inverse_length[a] * inverse_length[d];
    const double alpha = c * inverse_length[a] * inverse_length[a] - bc_over_ad;
    const double beta = dot[a][cc] * inverse_length[b] * inverse_length[d] +
                        dot[cc][d] * inverse_length[b] * inverse_length[a];
    const double gamma = dot[a][b] * inverse_length[cc] * inverse_length[d] +
                         dot[b][d] * inverse_length[cc] * inverse_length[a];
    const double delta = c * inverse_length[d] * inverse_length[d] - bc_over_ad;
    // -sin(beta) grad_{p_s} = alpha a' + beta b' - gamma c' - delta d'.
    out->coefficients(s, a) = minus_inverse_sin * alpha;
    out->coefficients(s, b) = minus_inverse_sin * beta;
    out->coefficients(s, cc) = -minus_inverse_sin * gamma;
    out->coefficients(s, d) = -minus_inverse_sin * delta;
  }
}

}  // namespace willmore

#endif  // WILLMORE_DIAMOND_ANGLE_H_
