#include "willmore/diamond_angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "test_util.h"

namespace willmore {
namespace {

using Eigen::Vector3d;

// The paper's defining formula, evaluated naively.
double BetaByAcos(const Vector3d p[4]) {
  const Vector3d A = (p[1] - p[0]).normalized(), B = (p[2] - p[1]).normalized(),
                 C = (p[3] - p[2]).normalized(), D = (p[0] - p[3]).normalized();
  const double c =
      A.dot(C) * B.dot(D) - A.dot(B) * C.dot(D) - B.dot(C) * D.dot(A);
  return std::acos(std::max(-1.0, std::min(1.0, c)));
}

// The angle between the circumcircles, from their tangents at a common
// point: an independent construction of beta.
double BetaFromCircles(const Vector3d p[4]) {
  // Triangles (i, j, l) = (p3, p1, p2) and (j, i, k) = (p1, p3, p0) share
  // the edge (i, j).  The tangent at i of the circle through (x, y, z), in
  // the direction x -> y -> z, is the reflection of (y - x) in the chord
  // direction... computed here via the circumcentre.
  auto tangent_at = [](const Vector3d& x, const Vector3d& y,
                       const Vector3d& z) {
    const Vector3d a = y - x, b = z - x;
    const Vector3d n = a.cross(b);
    const Vector3d centre =
        x + (b.squaredNorm() * n.cross(a) + a.squaredNorm() * b.cross(n)) /
                (2 * n.squaredNorm());
    // Orbit direction x -> y -> z about the normal n.
    return n.cross(x - centre).normalized();
  };
  const Vector3d t1 = tangent_at(p[3], p[1], p[2]);
  const Vector3d t2 = tangent_at(p[3], p[0], p[1]);
  return std::acos(std::max(-1.0, std::min(1.0, t1.dot(t2))));
}

class DiamondAngleTest : public ::testing::Test {
 protected:
  void RandomDiamond(Vector3d p[4]) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (int m = 0; m < 4; ++m) p[m] = Vector3d(u(rng_), u(rng_), u(rng_));
  }
  std::mt19937 rng_{7};
};

TEST_F(DiamondAngleTest, MatchesDefiningFormulaAndCircleConstruction) {
  for (int trial = 0; trial < 200; ++trial) {
    Vector3d p[4];
    RandomDiamond(p);
    const double beta = DiamondAngle(p[0], p[1], p[2], p[3]);
    EXPECT_NEAR(beta, BetaByAcos(p), 1e-7);
    EXPECT_NEAR(beta, BetaFromCircles(p), 1e-7);
    EXPECT_GE(beta, 0);
    EXPECT_LE(beta, M_PI);
  }
}

TEST_F(DiamondAngleTest, InvariantUnderCyclicShiftsAndReflections) {
  for (int trial = 0; trial < 50; ++trial) {
    Vector3d p[4];
    RandomDiamond(p);
    const double beta = DiamondAngle(p[0], p[1], p[2], p[3]);
    EXPECT_NEAR(DiamondAngle(p[1], p[2], p[3], p[0]), beta, 1e-13);
    EXPECT_NEAR(DiamondAngle(p[2], p[3], p[0], p[1]), beta, 1e-13);
    EXPECT_NEAR(DiamondAngle(p[3], p[0], p[1], p[2]), beta, 1e-13);
    EXPECT_NEAR(DiamondAngle(p[3], p[2], p[1], p[0]), beta, 1e-13);
    EXPECT_NEAR(DiamondAngle(p[0], p[3], p[2], p[1]), beta, 1e-13);
  }
}

// A planar diamond: beta = |pi - (sum of the two angles opposite the
// edge)|, the Delaunay criterion; cocircular points give exactly zero.
TEST_F(DiamondAngleTest, PlanarDiamondIsPiMinusOppositeAngles) {
  const Vector3d k(0, -1, 0), j(1, 0, 0), i(-1, 0, 0);
  const double angle_k = M_PI / 2;
  for (double height : {2.0, 0.5}) {
    const Vector3d l(0, height, 0);
    const double angle_l = 2 * std::atan2(1, height);
    EXPECT_NEAR(DiamondAngle(k, j, l, i), std::abs(M_PI - angle_k - angle_l),
                1e-14);
  }
  EXPECT_NEAR(DiamondAngle(k, j, Vector3d(0, 1, 0), i), 0, 1e-15);
}

// Near beta = 0, acos resolves nothing below ~1e-8; the quaternion form
// keeps relative accuracy.  Moving l off the common circle by t changes
// beta linearly in t.
TEST_F(DiamondAngleTest, AccurateForTinyAngles) {
  const Vector3d k(0, -1, 0), j(1, 0, 0), i(-1, 0, 0);
  const double beta1 = DiamondAngle(k, j, Vector3d(0, 1 + 1e-4, 0), i);
  for (double t : {1e-6, 1e-9, 1e-12}) {
    const double beta = DiamondAngle(k, j, Vector3d(0, 1 + t, 0), i);
    EXPECT_NEAR(beta / t, beta1 / 1e-4, 1e-3 * beta1 / 1e-4) << "t = " << t;
  }
}

TEST_F(DiamondAngleTest, GradientMatchesFiniteDifferences) {
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Vector3d p[4];
    RandomDiamond(p);
    const Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleDerivative d;
    DiamondAngleAndDerivative(points, kDefaultSingularSinBeta, &d);
    if (d.sin_beta < 0.05) continue;  // the cone point: no derivative
    ++checked;
    EXPECT_NEAR(d.beta, DiamondAngle(p[0], p[1], p[2], p[3]), 1e-15);
    Eigen::VectorXd x(12);
    for (int m = 0; m < 4; ++m) x.segment<3>(3 * m) = p[m];
    auto f = [](const Eigen::VectorXd& y) {
      return DiamondAngle(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6),
                          y.segment<3>(9));
    };
    const Eigen::VectorXd numeric = testing::CentralDifferences(f, x, 1e-6);
    Eigen::VectorXd analytic(12);
    for (int s = 0; s < 4; ++s) {
      Vector3d g = Vector3d::Zero();
      for (int m = 0; m < 4; ++m)
        g += d.coefficients(s, m) * (p[(m + 1) % 4] - p[m]);
      analytic.segment<3>(3 * s) = g;
    }
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm())
        << "trial " << trial;
    // Coordinate by coordinate too: a wrong small entry hides in a norm.
    for (int c = 0; c < 12; ++c) {
      EXPECT_NEAR(analytic[c], numeric[c], 1e-6 * numeric.norm())
          << "trial " << trial << ", coordinate " << c;
    }
  }
  // Most random diamonds are far from the cone point.
  EXPECT_GE(checked, 80);
}

// Each row of coefficients is the f1 of the shifted cycle: the gradient at
// p1 computed as p0 of the shifted diamond (p1, p2, p3, p0) must agree.
TEST_F(DiamondAngleTest, PermutationFormulaIsConsistent) {
  Vector3d p[4];
  RandomDiamond(p);
  const Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
  const Vector3d* shifted[4] = {&p[1], &p[2], &p[3], &p[0]};
  DiamondAngleDerivative d, e;
  DiamondAngleAndDerivative(points, kDefaultSingularSinBeta, &d);
  DiamondAngleAndDerivative(shifted, kDefaultSingularSinBeta, &e);
  for (int m = 0; m < 4; ++m) {
    EXPECT_NEAR(d.coefficients(1, (m + 1) % 4), e.coefficients(0, m), 1e-12);
  }
}

TEST_F(DiamondAngleTest, SingularDiamondHasZeroGradient) {
  const Vector3d k(0, -1, 0), j(1, 0, 0), l(0, 1, 0), i(-1, 0, 0);
  const Vector3d* points[4] = {&k, &j, &l, &i};
  DiamondAngleDerivative d;
  DiamondAngleAndDerivative(points, kDefaultSingularSinBeta, &d);
  EXPECT_TRUE(d.singular);
  EXPECT_EQ(d.coefficients.norm(), 0);
  EXPECT_NEAR(d.beta, 0, 1e-15);
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// The fast atan2 against the C library, across [0, pi] and at the ends.
TEST(Atan2NonNegativeTest, MatchesStdAtan2WithinTwoUlp) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0, M_PI);
  std::uniform_real_distribution<double> exponent(-30, 30);
  double worst = 0;
  for (int trial = 0; trial < 1000000; ++trial) {
    const double t = angle(rng), r = std::pow(2.0, exponent(rng));
    const double y = std::abs(r * std::sin(t)), x = r * std::cos(t);
    const double expected = std::atan2(y, x);
    const double got = internal::Atan2NonNegative(y, x);
    if (expected > 0)
      worst = std::max(worst, std::abs(got - expected) / expected);
  }
  EXPECT_LT(worst, 2.5 * std::numeric_limits<double>::epsilon());
  for (double y : {0.0, 1e-300, 1e-17, 1e-8, 1.0}) {
    for (double x : {-1.0, -1e-300, 0.0, 1e-300, 1.0}) {
      const double expected = std::atan2(y, x);
      EXPECT_NEAR(internal::Atan2NonNegative(y, x), expected,
                  2.5 * std::numeric_limits<double>::epsilon() * expected)
          << y << " " << x;
    }
  }
}

// The fused kernel's gradient equals the coefficient form's.
TEST(DiamondAngleAndGradientTest, AgreesWithCoefficientForm) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Vector3d p[4];
    for (auto& q : p) q = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleDerivative d;
    DiamondAngleAndDerivative(points, kDefaultSingularSinBeta, &d);
    Eigen::Vector3d g[4];
    double beta;
    ASSERT_TRUE(
        DiamondAngleAndGradient(points, kDefaultSingularSinBeta, &beta, g));
    EXPECT_EQ(beta, d.beta);
    for (int s = 0; s < 4; ++s) {
      Eigen::Vector3d expected = Eigen::Vector3d::Zero();
      for (int m = 0; m < 4; ++m)
        expected += d.coefficients(s, m) * (p[(m + 1) % 4] - p[m]);
      EXPECT_LT((g[s] - expected).norm(), 1e-12 * (1 + expected.norm()));
    }
  }
}

}  // namespace
}  // namespace willmore
