// Forward-mode dual numbers with N derivative slots: the value of a scalar
// and its gradient with respect to N inputs, carried through arithmetic and
// sqrt by the chain rule.  Applied to the analytic gradient of an angle
// term (Equation (1)), they give the term's exact Hessian, one column per
// slot, with no truncation error (willmore_hessian.cc).
//
// Only what that gradient needs is defined: +, -, *, / and sqrt.
#ifndef WILLMORE_FORWARD_DUAL_H_
#define WILLMORE_FORWARD_DUAL_H_

#include <Eigen/Core>
#include <cmath>

namespace willmore {
namespace internal {

template <int N>
struct ForwardDual {
  using Slots = Eigen::Matrix<double, N, 1>;
  double value = 0;
  Slots slots = Slots::Zero();

  ForwardDual() = default;
  // A constant: no derivative.
  ForwardDual(double v) : value(v) {}  // NOLINT(runtime/explicit)
  ForwardDual(double v, const Slots& s) : value(v), slots(s) {}
  // The input number `slot` itself.
  static ForwardDual Variable(double v, int slot) {
    ForwardDual x(v);
    x.slots[slot] = 1;
    return x;
  }

  ForwardDual& operator+=(const ForwardDual& b) {
    value += b.value;
    slots += b.slots;
    return *this;
  }
  ForwardDual& operator-=(const ForwardDual& b) {
    value -= b.value;
    slots -= b.slots;
    return *this;
  }
};

template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator+(const ForwardDual<N>& a,
                                             const ForwardDual<N>& b) {
  return {a.value + b.value, a.slots + b.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator-(const ForwardDual<N>& a,
                                             const ForwardDual<N>& b) {
  return {a.value - b.value, a.slots - b.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator-(const ForwardDual<N>& a) {
  return {-a.value, -a.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator*(const ForwardDual<N>& a,
                                             const ForwardDual<N>& b) {
  return {a.value * b.value, b.value * a.slots + a.value * b.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator*(double a,
                                             const ForwardDual<N>& b) {
  return {a * b.value, a * b.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator*(const ForwardDual<N>& a,
                                             double b) {
  return {a.value * b, b * a.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator/(const ForwardDual<N>& a,
                                             const ForwardDual<N>& b) {
  const double inverse = 1.0 / b.value;
  const double quotient = a.value * inverse;
  return {quotient, inverse * (a.slots - quotient * b.slots)};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> operator/(double a,
                                             const ForwardDual<N>& b) {
  const double inverse = 1.0 / b.value;
  const double quotient = a * inverse;
  return {quotient, (-quotient * inverse) * b.slots};
}
template <int N>
EIGEN_STRONG_INLINE ForwardDual<N> sqrt(const ForwardDual<N>& a) {
  const double root = std::sqrt(a.value);
  return {root, (0.5 / root) * a.slots};
}

inline double Value(double x) { return x; }
template <int N>
double Value(const ForwardDual<N>& x) {
  return x.value;
}

}  // namespace internal
}  // namespace willmore

#endif  // WILLMORE_FORWARD_DUAL_H_
