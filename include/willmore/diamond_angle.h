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
//
// Kink smoothing.  Four points are cocircular on a set of codimension two,
// and beta grows like the distance from it: a cone, not a crease.  Where
// the minimiser keeps diamonds cocircular (the curvature-line grid of a
// torus of revolution, whose quads are isosceles trapezoids), every
// gradient solver stalls at the cone points: the steepest direction twists
// the quads, which costs beta to first order.  Within a radius r > 0 the
// smoothed term
//
//   h_r(beta) = beta                                     for beta >= r,
//               3 r / 8 + 3 beta^2 / (4 r) - beta^4 / (8 r^3)   below,
//
// replaces beta.  It matches beta's value, slope and (zero) curvature at r,
// and is a polynomial in beta^2, which is smooth in the points (2 (1 - cos
// beta) to leading order): h_r is twice continuously differentiable, so
// Newton's quadratic model holds across r.  Its gradient is h_r'(beta)
// grad beta = -(h_r'(beta) / sin beta) grad cos beta with
// h_r'(beta) / sin beta = (beta / sin beta) (3 - beta^2 / r^2) / (2 r),
// where beta / sin beta is the series of BetaOverSinBeta in 1 - cos beta:
// no division by sin beta, so no singular rule is needed inside r.
#ifndef WILLMORE_DIAMOND_ANGLE_H_
#define WILLMORE_DIAMOND_ANGLE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace willmore {

// The default threshold on |sin beta| below which a diamond's gradient is
// taken as zero.
constexpr double kDefaultSingularSinBeta = 1e-6;

// The largest kink radius (radians, the kink smoothing above) for which
// internal::BetaOverSinBeta is exact.
constexpr double kMaxKinkRadius = 0.5;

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

// Cephes' rational approximation of atan(t) - t for |t| <= 0.66, as
// t z P(z) / Q(z) with z = t^2; shared by the scalar and the batched kernel.
inline double AtanReducedCorrection(double t) {
  const double z = t * t;
  const double p =
      (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z -
        7.500855792314704667340e1) *
           z -
       1.228866684490136173410e2) *
          z -
      6.485021904942025371773e1;
  const double q =
      ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z +
        4.328810604912902668951e2) *
           z +
       4.853903996359136964868e2) *
          z +
      1.945506571482613964425e2;
  return t * z * p / q;
}

// The range reduction of atan2(y, x) for y >= 0 to t in [-0.66, 0.66]:
// atan2(y, |x|) = offset + atan(numerator / denominator) + extra, written
// with selects only (the batched kernel needs it branch-free).
struct AtanReduction {
  double numerator, denominator, offset, extra;
};

inline AtanReduction ReduceAtan2(double y, double ax) {
  constexpr double kPiOver2 = 1.57079632679489661923;
  constexpr double kPiOver4 = 0.78539816339744830962;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - kPiOver2
  const bool big = y > 2.41421356237309504880 * ax;  // t > tan(3 pi / 8)
  const bool middle = !big && y > 0.66 * ax;
  return {big ? -ax : (middle ? y - ax : y), big ? y : (middle ? y + ax : ax),
          big ? kPiOver2 : (middle ? kPiOver4 : 0.0),
          big ? kMoreBits : (middle ? 0.5 * kMoreBits : 0.0)};
}

// atan2(y, x) for y >= 0, in [0, pi], after Cephes' atan (S. Moshier): one
// division and a degree 4/5 rational function, within 2 ulp of std::atan2
// (tests/diamond_angle_test.cc).
inline double Atan2NonNegative(double y, double x) {
  const double ax = x < 0 ? -x : x;
  const AtanReduction r = ReduceAtan2(y, ax);
  // Select first, divide unconditionally (y = 0 = x gives t = 0).
  const double t = r.numerator / (r.denominator > 0 ? r.denominator : 1.0);
  const double angle = r.offset + ((AtanReducedCorrection(t) + t) + r.extra);
  // atan2(y, x) = pi - atan(y / |x|) for x < 0; exact ends for y = 0.
  return y > 0 ? (x < 0 ? M_PI - angle : angle) : (x < 0 ? M_PI : 0.0);
}

// Equation (1) for the diamond cycle shifted by s: the coefficients of
// e_s, e_{s+1}, e_{s+2}, e_{s+3} in grad_{p_s} beta, from the unit-vector
// dot products dot[m][n] = <E_m, E_n>, the inverse edge lengths, cos beta
// and -1/sin beta.  Shared by the scalar frame and the batched kernel.
// Templated on the scalar so that the Hessian (willmore_hessian.cc) can
// differentiate this very formula with dual numbers.
template <typename T>
inline void F1Coefficients(int s, const T dot[4][4], const T inverse_length[4],
                           const T& cos_beta, const T& minus_inverse_sin,
                           T coefficient[4]) {
  const int a = s, b = (s + 1) & 3, c = (s + 2) & 3, d = (s + 3) & 3;
  const T bc_over_ad = dot[b][c] * inverse_length[a] * inverse_length[d];
  const T alpha = cos_beta * inverse_length[a] * inverse_length[a] - bc_over_ad;
  const T beta = inverse_length[b] * (dot[a][c] * inverse_length[d] +
                                      dot[c][d] * inverse_length[a]);
  const T gamma = inverse_length[c] * (dot[a][b] * inverse_length[d] +
                                       dot[b][d] * inverse_length[a]);
  const T delta = cos_beta * inverse_length[d] * inverse_length[d] - bc_over_ad;
  // -sin(beta) grad_{p_s} = alpha a' + beta b' - gamma c' - delta d'.
  coefficient[0] = minus_inverse_sin * alpha;
  coefficient[1] = minus_inverse_sin * beta;
  coefficient[2] = -minus_inverse_sin * gamma;
  coefficient[3] = -minus_inverse_sin * delta;
}

// beta / sin beta as a power series in t = 1 - cos beta, for any scalar T
// (the Hessian runs it on dual numbers): g(c) = acos(c) / sqrt(1 - c^2)
// solves (1 - c^2) g' - c g = -1, so g = sum a_n t^n with a_0 = 1 and
// a_n = n / (2 n + 1) a_{n - 1}.  The ratio of terms is below t / 2, so
// for beta <= 0.5 (t <= 0.123) the 14 terms are exact to 1e-17.
template <typename T>
inline T BetaOverSinBeta(const T& t) {
  constexpr int kTerms = 14;
  double a[kTerms];
  a[0] = 1;
  for (int n = 1; n < kTerms; ++n) a[n] = a[n - 1] * n / (2.0 * n + 1);
  T sum = T(a[kTerms - 1]);
  for (int n = kTerms - 2; n >= 0; --n) sum = sum * t + T(a[n]);
  return sum;
}

// The kink smoothing's h_r(beta) below r, and its factor
// h_r'(beta) / sin beta from t = 1 - cos beta (beta^2 = t (2 - t)
// (beta / sin beta)^2), for any scalar T.
inline double SmoothedKinkAngle(double beta, double r) {
  const double s = beta * beta / (r * r);
  return r * (0.375 + s * (0.75 - 0.125 * s));
}
template <typename T>
inline T SmoothedKinkFactor(const T& t, double r) {
  const T ratio = BetaOverSinBeta(t);
  const T s = t * (T(2.0) - t) * ratio * ratio * T(1 / (r * r));
  return ratio * (T(3.0) - s) * T(0.5 / r);
}

// What every evaluation of a diamond needs: its edge vectors, their lengths
// and unit vectors, and cos and sin of beta.
struct DiamondFrame {
  Eigen::Vector3d edge[4];
  Eigen::Vector3d unit[4];
  double inverse_length[4];
  double cos_beta;
  double sin_beta;

  // The arithmetic is written out exactly as in the batched kernel
  // (src/diamond_batch.h), so that both decide the singular rule on the
  // very same sin beta: K (built from this frame) and the gradient (from
  // the batch) never disagree about which diamonds are singular.
  explicit DiamondFrame(const Eigen::Vector3d* const p[4]) {
    double u[4][3];
    for (int m = 0; m < 4; ++m) {
      const Eigen::Vector3d& from = *p[m];
      const Eigen::Vector3d& to = *p[(m + 1) & 3];
      double e[3];
      for (int c = 0; c < 3; ++c) e[c] = to[c] - from[c];
      inverse_length[m] =
          1.0 / std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      for (int c = 0; c < 3; ++c) u[m][c] = e[c] * inverse_length[m];
      edge[m] = Eigen::Vector3d(e[0], e[1], e[2]);
      unit[m] = Eigen::Vector3d(u[m][0], u[m][1], u[m][2]);
    }
    // Q = (A B)(C D) with u v = (-<u,v>, u x v) for imaginary u, v.
    const double r1 =
        -(u[0][0] * u[1][0] + u[0][1] * u[1][1] + u[0][2] * u[1][2]);
    const double r2 =
        -(u[2][0] * u[3][0] + u[2][1] * u[3][1] + u[2][2] * u[3][2]);
    const double i1[3] = {u[0][1] * u[1][2] - u[0][2] * u[1][1],
                          u[0][2] * u[1][0] - u[0][0] * u[1][2],
                          u[0][0] * u[1][1] - u[0][1] * u[1][0]};
    const double i2[3] = {u[2][1] * u[3][2] - u[2][2] * u[3][1],
                          u[2][2] * u[3][0] - u[2][0] * u[3][2],
                          u[2][0] * u[3][1] - u[2][1] * u[3][0]};
    cos_beta =
        i1[0] * i2[0] + i1[1] * i2[1] + i1[2] * i2[2] - r1 * r2;  // -Re Q
    const double q[3] = {
        r1 * i2[0] + r2 * i1[0] + i1[1] * i2[2] - i1[2] * i2[1],
        r1 * i2[1] + r2 * i1[1] + i1[2] * i2[0] - i1[0] * i2[2],
        r1 * i2[2] + r2 * i1[2] + i1[0] * i2[1] - i1[1] * i2[0]};
    sin_beta = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);  // |Im Q|
  }

  double beta() const { return Atan2NonNegative(sin_beta, cos_beta); }

  // Equation (1) for the cycle shifted by s, as the coefficients of
  // e_s, e_{s+1}, e_{s+2}, e_{s+3} in grad_{p_s} beta.  `dot[m][n]` holds
  // <E_m, E_n>.
  void F1(int s, const double dot[4][4], double minus_inverse_sin,
          double coefficient[4]) const {
    F1Coefficients(s, dot, inverse_length, cos_beta, minus_inverse_sin,
                   coefficient);
  }

  void Dots(double dot[4][4]) const {
    for (int m = 0; m < 4; ++m) {
      for (int n = m + 1; n < 4; ++n) {
        dot[m][n] = dot[n][m] = unit[m][0] * unit[n][0] +
                                unit[m][1] * unit[n][1] +
                                unit[m][2] * unit[n][2];
      }
    }
  }
};

}  // namespace internal

// beta of the diamond p0 p1 p2 p3 = (k, j, l, i).
inline double DiamondAngle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& p2,
                           const Eigen::Vector3d& p3) {
  const Eigen::Vector3d* const p[4] = {&p0, &p1, &p2, &p3};
  return internal::DiamondFrame(p).beta();
}

// beta and the coefficients of its gradient, by Equation (1) and the f1
// permutations.  `p` holds the cycle (k, j, l, i).
inline void DiamondAngleAndDerivative(const Eigen::Vector3d* const p[4],
                                      double singular_sin_threshold,
                                      DiamondAngleDerivative* out) {
  const internal::DiamondFrame frame(p);
  out->cos_beta = frame.cos_beta;
  out->sin_beta = frame.sin_beta;
  out->beta = frame.beta();
  out->singular = !(frame.sin_beta >= singular_sin_threshold);
  if (out->singular) {
    out->coefficients.setZero();
    return;
  }
  double dot[4][4];
  frame.Dots(dot);
  const double minus_inverse_sin = -1.0 / frame.sin_beta;
  for (int s = 0; s < 4; ++s) {
    double coefficient[4];
    frame.F1(s, dot, minus_inverse_sin, coefficient);
    for (int m = 0; m < 4; ++m)
      out->coefficients(s, (s + m) & 3) = coefficient[m];
  }
}

// beta and its gradient at the four points (the fused energy loop's
// kernel).  Returns false, with `gradient` untouched, for a singular
// diamond.  The fourth gradient follows from translation invariance:
// the four sum to zero.
inline bool DiamondAngleAndGradient(const Eigen::Vector3d* const p[4],
                                    double singular_sin_threshold, double* beta,
                                    Eigen::Vector3d gradient[4]) {
  const internal::DiamondFrame frame(p);
  *beta = frame.beta();
  if (!(frame.sin_beta >= singular_sin_threshold)) return false;
  double dot[4][4];
  frame.Dots(dot);
  const double minus_inverse_sin = -1.0 / frame.sin_beta;
  gradient[3].setZero();
  for (int s = 0; s < 3; ++s) {
    double c[4];
    frame.F1(s, dot, minus_inverse_sin, c);
    gradient[s] = c[0] * frame.edge[s] + c[1] * frame.edge[(s + 1) & 3] +
                  c[2] * frame.edge[(s + 2) & 3] +
                  c[3] * frame.edge[(s + 3) & 3];
    gradient[3] -= gradient[s];
  }
  return true;
}

}  // namespace willmore

#endif  // WILLMORE_DIAMOND_ANGLE_H_
