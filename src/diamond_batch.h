// The fused diamond kernel over a batch of diamonds at once (internal).
//
// Same mathematics as DiamondAngleAndGradient (diamond_angle.h), written
// lane by lane without branches over structure-of-arrays storage so that
// the compiler turns each loop into SIMD instructions (two doubles a
// register with the baseline SSE2, four with AVX2).  The scalar kernel stays
// the reference: tests/willmore_energy_test.cc checks that both agree.
#ifndef WILLMORE_SRC_DIAMOND_BATCH_H_
#define WILLMORE_SRC_DIAMOND_BATCH_H_

#include <cmath>

#include "willmore/diamond_angle.h"

namespace willmore {
namespace internal {

constexpr int kDiamondBatch = 8;

// A loop over the kernel compiled three times, for the baseline SSE2, for
// AVX2 and for AVX-512, and the processor's best taken when the program
// loads (GCC's and clang's function multi-versioning, through ifunc).  Four
// and eight lanes a register run the kernel twice as fast as two
// (tools/energy_benchmark on an AMD EPYC with AVX-512: 25 to 55 million
// diamonds a second on one core, 42 to 83 million on two).  No clone fuses a
// multiply and an add (-ffp-contract=off, CMakeLists.txt), so every clone
// gives the same bits.
// Where the loader cannot pick a copy (no glibc ifunc) or the build already
// targets AVX-512 (-march=native), one copy.
#if defined(__x86_64__) && defined(__linux__) && defined(__GLIBC__) && \
    (defined(__GNUC__) || defined(__clang__)) && !defined(__AVX512F__)
#define WILLMORE_DIAMOND_KERNEL_CLONES \
  __attribute__((target_clones("default", "avx2", "avx512f")))
#else
#define WILLMORE_DIAMOND_KERNEL_CLONES
#endif

struct DiamondBatch {
  // Input: point[m][coordinate][lane], m = 0..3 for the cycle (k, j, l, i).
  double point[4][3][kDiamondBatch];
  // Output: beta, and the gradient at each point (zero where singular).
  double beta[kDiamondBatch];
  // 1 where the lane is singular (|sin beta| below the threshold: no
  // gradient), else 0, for the statistics.  A double, as every other
  // output: a bool array stopped the compiler vectorising the kernel (37%
  // slower).
  double singular[kDiamondBatch];
  double gradient[4][3][kDiamondBatch];
};

// With kSmoothed, lanes within kink_radius of a cone point give h_r (the
// kink smoothing of diamond_angle.h) and its gradient instead.  A template
// flag, not a test on the radius: the smoothing's series in every lane
// cost the plain kernel 37% of its speed.  Always inlined, so that a loop
// marked WILLMORE_DIAMOND_KERNEL_CLONES compiles it for each instruction
// set (a call would go to one baseline copy).
template <bool kSmoothed>
__attribute__((always_inline)) inline void EvaluateDiamondBatch(
    double singular_sin_threshold, double kink_radius, DiamondBatch* batch) {
  for (int l = 0; l < kDiamondBatch; ++l) {
    double e[4][3], u[4][3], inverse_length[4];
#pragma GCC unroll 4
    for (int m = 0; m < 4; ++m) {
      const int n = (m + 1) & 3;
#pragma GCC unroll 4
      for (int c = 0; c < 3; ++c)
        e[m][c] = batch->point[n][c][l] - batch->point[m][c][l];
      inverse_length[m] =
          1.0 /
          std::sqrt(e[m][0] * e[m][0] + e[m][1] * e[m][1] + e[m][2] * e[m][2]);
#pragma GCC unroll 4
      for (int c = 0; c < 3; ++c) u[m][c] = e[m][c] * inverse_length[m];
    }
    double dot[4][4];
#pragma GCC unroll 4
    for (int m = 0; m < 4; ++m) {
#pragma GCC unroll 4
      for (int n = m + 1; n < 4; ++n) {
        dot[m][n] = dot[n][m] =
            u[m][0] * u[n][0] + u[m][1] * u[n][1] + u[m][2] * u[n][2];
      }
    }
    // Q = (A B)(C D): Re Q = -cos beta, |Im Q| = sin beta.
    const double r1 = -dot[0][1], r2 = -dot[2][3];
    const double i1[3] = {u[0][1] * u[1][2] - u[0][2] * u[1][1],
                          u[0][2] * u[1][0] - u[0][0] * u[1][2],
                          u[0][0] * u[1][1] - u[0][1] * u[1][0]};
    const double i2[3] = {u[2][1] * u[3][2] - u[2][2] * u[3][1],
                          u[2][2] * u[3][0] - u[2][0] * u[3][2],
                          u[2][0] * u[3][1] - u[2][1] * u[3][0]};
    const double cos_beta =
        i1[0] * i2[0] + i1[1] * i2[1] + i1[2] * i2[2] - r1 * r2;
    const double q[3] = {
        r1 * i2[0] + r2 * i1[0] + i1[1] * i2[2] - i1[2] * i2[1],
        r1 * i2[1] + r2 * i1[1] + i1[2] * i2[0] - i1[0] * i2[2],
        r1 * i2[2] + r2 * i1[2] + i1[0] * i2[1] - i1[1] * i2[0]};
    const double sin_beta = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);

    const double beta = Atan2NonNegative(sin_beta, cos_beta);
    const bool smoothed = kSmoothed && beta < kink_radius;
    batch->beta[l] = smoothed ? SmoothedKinkAngle(beta, kink_radius) : beta;

    // Equation (1) for the cycle shifted by s = 0, 1, 2; the fourth
    // gradient is minus the sum of the others.  Singular lanes get zero;
    // smoothed ones the factor h_r'(beta) / sin beta.
    const bool regular = sin_beta >= singular_sin_threshold;
    batch->singular[l] = regular ? 0.0 : 1.0;
    const double inverse_sin = 1.0 / (regular ? sin_beta : 1.0);
    double minus_inverse_sin = regular ? -inverse_sin : 0.0;
    if constexpr (kSmoothed) {
      if (smoothed)
        minus_inverse_sin = -SmoothedKinkFactor(1.0 - cos_beta, kink_radius);
    }
    double last[3] = {0, 0, 0};
#pragma GCC unroll 4
    for (int s = 0; s < 3; ++s) {
      const int a = s, b = (s + 1) & 3, c = (s + 2) & 3, d = (s + 3) & 3;
      double k[4];
      F1Coefficients(s, dot, inverse_length, cos_beta, minus_inverse_sin, k);
      const double ka = k[0], kb = k[1], kc = k[2], kd = k[3];
#pragma GCC unroll 4
      for (int q = 0; q < 3; ++q) {
        const double g =
            ka * e[a][q] + kb * e[b][q] + kc * e[c][q] + kd * e[d][q];
        batch->gradient[s][q][l] = g;
        last[q] -= g;
      }
    }
#pragma GCC unroll 4
    for (int k = 0; k < 3; ++k) batch->gradient[3][k][l] = last[k];
  }
}

}  // namespace internal
}  // namespace willmore

#endif  // WILLMORE_SRC_DIAMOND_BATCH_H_
