#include "willmore/corner_angle.h"

#include <gtest/gtest.h>

#include <random>

#include "test_util.h"
#include "willmore/diamond_angle.h"

namespace willmore {
namespace {

using Eigen::Vector3d;

TEST(CornerAngleTest, ValueIsPiMinusAngle) {
  EXPECT_NEAR(
      CornerAngleTerm(Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d(0, 2, 0)),
      M_PI / 2, 1e-15);
  EXPECT_NEAR(
      CornerAngleTerm(Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d(-3, 0, 0)),
      0, 1e-15);
  EXPECT_NEAR(CornerAngleTerm(Vector3d::Zero(), Vector3d(1, 0, 0),
                              Vector3d(0.5, std::sqrt(3.0) / 2, 0)),
              2 * M_PI / 3, 1e-15);
}

TEST(CornerAngleTest, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd x(9);
    for (int i = 0; i < 9; ++i) x[i] = u(rng);
    auto f = [](const Eigen::VectorXd& y) {
      return CornerAngleTerm(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6));
    };
    CornerAngleDerivative d;
    const Vector3d o = x.segment<3>(0), a = x.segment<3>(3),
                   b = x.segment<3>(6);
    CornerAngleTermAndDerivative(o, a, b, kDefaultSingularSinBeta, &d);
    if (d.sin_theta < 0.05) continue;
    ++checked;
    const Vector3d arm_u = a - o, arm_w = b - o;
    Eigen::VectorXd analytic(9);
    analytic.segment<3>(3) = d.arm_a_u * arm_u + d.arm_a_w * arm_w;
    analytic.segment<3>(6) = d.arm_b_u * arm_u + d.arm_b_w * arm_w;
    analytic.segment<3>(0) = -(analytic.segment<3>(3) + analytic.segment<3>(6));
    const Eigen::VectorXd numeric = testing::CentralDifferences(f, x, 1e-6);
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm());
    for (int c = 0; c < 9; ++c) {
      EXPECT_NEAR(analytic[c], numeric[c], 1e-6 * numeric.norm())
          << "trial " << trial << ", coordinate " << c;
    }
  }
  EXPECT_GE(checked, 80);
}

TEST(CornerAngleTest, StraightCornerIsSingular) {
  CornerAngleDerivative d;
  CornerAngleTermAndDerivative(Vector3d::Zero(), Vector3d(1, 0, 0),
                               Vector3d(-1, 0, 0), kDefaultSingularSinBeta, &d);
  EXPECT_TRUE(d.singular);
  EXPECT_EQ(d.arm_a_u, 0);
}

}  // namespace
}  // namespace willmore
