#include "chord_loss.h"

#include <algorithm>
#include <cmath>

namespace willmore {
namespace {

void ExactLoss(double s, double rho[3]) {
  const double q = s * (4 - s);
  rho[0] = 4 * std::asin(std::sqrt(s) / 2);
  rho[1] = 2 / std::sqrt(q);
  rho[2] = -(4 - 2 * s) / (q * std::sqrt(q));
}

}  // namespace

ChordLoss::ChordLoss(double lower_guard_angle, double upper_guard_angle) {
  const double lower = std::sin(lower_guard_angle / 2);
  const double upper = std::sin(upper_guard_angle / 2);
  lower_s_ = 4 * lower * lower;
  upper_s_ = 4 * upper * upper;  // measured from s = 4, as t = 4 - s
}

void ChordLoss::Evaluate(double s, double rho[3]) const {
  s = std::max(0.0, std::min(4.0, s));
  // rho is symmetric: rho(s) = 2 pi - rho(4 - s).  Evaluate the half
  // nearer its end, where the guard acts, in its own variable.
  const bool upper_half = s > 2;
  const double t = upper_half ? 4 - s : s;
  const double guard = upper_half ? upper_s_ : lower_s_;
  double h[3];
  if (t >= guard) {
    ExactLoss(t, h);
  } else {
    // h(t) = a t + b t^2 with h(t0), h'(t0) matched: exact at t = 0.
    double at[3];
    ExactLoss(guard, at);
    const double b = (at[1] * guard - at[0]) / (guard * guard);
    const double a = at[1] - 2 * b * guard;
    h[0] = a * t + b * t * t;
    h[1] = a + 2 * b * t;
    h[2] = 2 * b;
  }
  if (upper_half) {
    rho[0] = 2 * M_PI - h[0];
    rho[1] = h[1];
    rho[2] = -h[2];
  } else {
    rho[0] = h[0];
    rho[1] = h[1];
    rho[2] = h[2];
  }
}

}  // namespace willmore
