// Rings of a mesh of revolution, and the minimisation among surfaces of
// revolution that takes a torus of revolution to the Clifford torus.
#include "willmore/surface_of_revolution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "willmore/shapes.h"
#include "willmore/surface_constraints.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

// The torus of revolution R = 3, r = 1 on its 12 x 36 grid: 12 rings of 36
// vertices on the tube's circle, each joined to two others.
TEST(FindRevolutionRingsTest, FindsTheParallelsOfATorus) {
  const TriangleMesh torus = TorusOfRevolution(3, 1, 12, 36);
  RevolutionRings rings;
  std::string why;
  ASSERT_TRUE(FindRevolutionRings(torus, 1e-9, &rings, &why)) << why;
  ASSERT_EQ(rings.num_rings(), 12);
  std::vector<int> members(12, 0);
  for (int r : rings.ring_of_vertex) ++members[r];
  for (int r = 0; r < 12; ++r) {
    EXPECT_EQ(members[r], 36);
    EXPECT_NEAR(std::hypot(rings.profile(0, r) - 3, rings.profile(1, r)), 1,
                1e-12);
    EXPECT_GE(rings.neighbours[r][0], 0);
    EXPECT_GE(rings.neighbours[r][1], 0);
  }
  EXPECT_LT(rings.axis.norm(), 1e-12);
  // The rings put back where they are reproduce the mesh.
  Eigen::Matrix3Xd x = torus.positions;
  PlaceRings(rings, rings.profile, &x);
  EXPECT_LT((x - torus.positions).cwiseAbs().maxCoeff(), 1e-12);
}

// The latitude-longitude sphere: 7 parallels and the two poles, each pole
// a ring of one vertex on the axis with one neighbouring ring; its faces
// face outward (a positive volume, below the unit ball's).
TEST(FindRevolutionRingsTest, FindsTheParallelsAndPolesOfASphere) {
  const TriangleMesh sphere = LatitudeLongitudeSphere(8, 16);
  EXPECT_EQ(sphere.num_vertices(), 7 * 16 + 2);
  RevolutionRings rings;
  std::string why;
  ASSERT_TRUE(FindRevolutionRings(sphere, 1e-9, &rings, &why)) << why;
  ASSERT_EQ(rings.num_rings(), 9);
  int poles = 0;
  for (int r = 0; r < 9; ++r) {
    if (rings.profile(0, r) < 1e-12) {
      ++poles;
      EXPECT_EQ(rings.neighbours[r][1], -1);
    }
  }
  EXPECT_EQ(poles, 2);
  Eigen::Matrix3Xd unused;
  const double volume =
      VolumeAndGradient(sphere.positions, sphere.triangles, &unused);
  EXPECT_GT(volume, 0.9 * 4 * M_PI / 3);
  EXPECT_LT(volume, 4 * M_PI / 3);
}

TEST(FindRevolutionRingsTest, RefusesAMeshThatIsNotOfRevolution) {
  RevolutionRings rings;
  std::string why;
  EXPECT_FALSE(FindRevolutionRings(Icosphere(2), 1e-9, &rings, &why));
  EXPECT_FALSE(why.empty());
}

// W_bobenko and R/r (by a least-squares circle through the profile) of a
// mesh of revolution's rings.
struct TorusShape {
  double W_bobenko, aspect, roundness;
};

TorusShape Shape(const WillmoreEnergy& energy, const RevolutionRings& rings,
                 const Eigen::Matrix3Xd& x) {
  RevolutionRings now = rings;
  // Profile of the result, ring by ring (the first vertex of each ring).
  std::vector<int> first(rings.num_rings(), -1);
  for (int v = 0; v < static_cast<int>(rings.ring_of_vertex.size()); ++v) {
    if (first[rings.ring_of_vertex[v]] < 0) first[rings.ring_of_vertex[v]] = v;
  }
  const int n = rings.num_rings();
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  Eigen::Matrix2Xd profile(2, n);
  for (int r = 0; r < n; ++r) {
    const Eigen::Vector3d p = x.col(first[r]);
    profile.col(r) << std::hypot(p.x() - rings.axis.x(),
                                 p.y() - rings.axis.y()),
        p.z();
    A.row(r) << 2 * profile(0, r), 2 * profile(1, r), 1;
    b[r] = profile.col(r).squaredNorm();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  const double radius = std::sqrt(c[2] + c.head<2>().squaredNorm());
  double deviation = 0;
  for (int r = 0; r < n; ++r) {
    deviation = std::max(
        deviation, std::abs((profile.col(r) - c.head<2>()).norm() - radius));
  }
  return {energy.Evaluate(x) / 2, c[0] / radius, deviation / radius};
}

// The example: the 60 x 180 torus of revolution from R/r = 3 goes
// to the Clifford torus, R/r = sqrt 2 and W_bobenko = 2 pi^2 (the smooth
// values), and stays a torus of revolution with a round profile.  On
// this grid every diagonal is a cone point, where every solver over free
// positions stops at its start.
TEST(MinimizeAmongSurfacesOfRevolutionTest, TorusBecomesTheCliffordTorus) {
  const TriangleMesh torus = TorusOfRevolution(3, 1, 60, 180);
  RevolutionRings rings;
  std::string why;
  ASSERT_TRUE(FindRevolutionRings(torus, 1e-9, &rings, &why)) << why;
  const WillmoreEnergy energy(BuildTopology(torus), EnergyOptions{});
  Eigen::Matrix3Xd x = torus.positions;
  StoppingRules rules;
  rules.max_iterations = 3000;
  const SolveSummary summary = MinimizeAmongSurfacesOfRevolution(
      energy, torus.triangles, rings, {}, RevolutionOptions{}, rules, &x);
  EXPECT_EQ(summary.termination, Termination::kConvergence) << summary.message;
  const TorusShape shape = Shape(energy, rings, x);
  EXPECT_NEAR(shape.W_bobenko / (2 * M_PI * M_PI), 1, 0.01);
  EXPECT_NEAR(shape.aspect / std::sqrt(2.0), 1, 0.02);
  EXPECT_LT(shape.roundness, 0.01);
  // Still of revolution: the same rings are found again.
  TriangleMesh result = torus;
  result.positions = x;
  RevolutionRings again;
  ASSERT_TRUE(FindRevolutionRings(result, 1e-9, &again, &why)) << why;
  EXPECT_EQ(again.num_rings(), rings.num_rings());
  EXPECT_NEAR(summary.final_W, energy.Evaluate(x), 1e-12);
  EXPECT_LT(summary.final_W, summary.initial_W);
}

// The red blood cell among the surfaces of revolution: the oblate spheroid
// of reduced volume 0.62 on a 40 x 80 latitude-longitude grid, area and
// volume held, becomes the biconcave discocyte: thinner on the axis than
// at its thickest, round by construction, area and volume held to 1e-8,
// and W lower than at the start.
TEST(MinimizeAmongSurfacesOfRevolutionTest, OblateSpheroidBecomesADiscocyte) {
  const TriangleMesh start =
      ScaledToReducedVolume(LatitudeLongitudeSphere(40, 80), 0.62, true);
  RevolutionRings rings;
  std::string why;
  ASSERT_TRUE(FindRevolutionRings(start, 1e-9, &rings, &why)) << why;
  const WillmoreEnergy energy(BuildTopology(start), EnergyOptions{});
  Eigen::Matrix3Xd x = start.positions;
  Eigen::Matrix3Xd unused;
  SurfaceConstraints targets;
  targets.area = AreaAndGradient(x, start.triangles, &unused);
  targets.volume = VolumeAndGradient(x, start.triangles, &unused);
  StoppingRules rules;
  rules.max_iterations = 6000;
  const SolveSummary summary = MinimizeAmongSurfacesOfRevolution(
      energy, start.triangles, rings, targets, RevolutionOptions{}, rules, &x);
  EXPECT_EQ(summary.termination, Termination::kConvergence) << summary.message;
  ASSERT_TRUE(summary.constraints.has_value());
  EXPECT_NEAR(AreaAndGradient(x, start.triangles, &unused) / *targets.area, 1,
              1e-8);
  EXPECT_NEAR(VolumeAndGradient(x, start.triangles, &unused) / *targets.volume,
              1, 1e-8);
  EXPECT_LT(summary.constraints->relative_violation, 1e-8);
  // W is scale-invariant, so at a constrained critical point the Euler
  // relation 3 p V = 2 sigma A holds (surface_constraints.h): a check of
  // the fitted pressure and tension that needs no solver.
  const ConstraintReport& report = *summary.constraints;
  const double euler_p = 3 * report.multipliers.pressure * report.volume;
  const double euler_sigma = 2 * report.multipliers.tension * report.area;
  EXPECT_NEAR(euler_p / euler_sigma, 1, 0.01) << euler_p << " " << euler_sigma;
  EXPECT_LT(summary.final_W, 0.6 * summary.initial_W);
  // The thickness on the axis (between the poles) against the thickest
  // part (twice the largest height of a ring above the middle plane).
  const double middle = 0.5 * (x.row(2).maxCoeff() + x.row(2).minCoeff());
  double axis = 0, thickest = 0;
  for (int v = 0; v < x.cols(); ++v) {
    const double thickness = 2 * std::abs(x(2, v) - middle);
    thickest = std::max(thickest, thickness);
    if ((x.col(v).head<2>() - rings.axis).norm() < 1e-9)
      axis = std::max(axis, thickness);
  }
  EXPECT_LT(axis, 0.6 * thickest) << axis << " " << thickest;
}

}  // namespace
}  // namespace willmore
