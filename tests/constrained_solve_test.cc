// Willmore surfaces at fixed area and volume: the red blood cell's
// discocyte from an oblate start, a prolate start that stays prolate, and
// the constraints held by every iterate of a flow.
#include <gtest/gtest.h>

#include <cmath>

#include "willmore/cone_point_continuation.h"
#include "willmore/errors.h"
#include "willmore/flow.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/surface_constraints.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

struct Measures {
  double area, volume;
};
Measures Measure(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t) {
  return {AreaAndGradient(x, t, nullptr), VolumeAndGradient(x, t, nullptr)};
}

// The thickness along the z axis (over the vertices within 0.1 of the
// radius of it) and the largest thickness anywhere.
void Thicknesses(const Eigen::Matrix3Xd& x, double* axis, double* largest) {
  const double radius = x.row(0).cwiseAbs().maxCoeff();
  double top = -1e300, bottom = 1e300;
  for (int v = 0; v < x.cols(); ++v) {
    if (std::hypot(x(0, v), x(1, v)) < 0.1 * radius) {
      top = std::max(top, x(2, v));
      bottom = std::min(bottom, x(2, v));
    }
  }
  *axis = top - bottom;
  *largest = x.row(2).maxCoeff() - x.row(2).minCoeff();
}

SurfaceConstraints HoldBoth(const TriangleMesh& mesh) {
  const Measures m = Measure(mesh.positions, mesh.triangles);
  SurfaceConstraints targets;
  targets.area = m.area;
  targets.volume = m.volume;
  return targets;
}

// preconditioned-lbfgs (the automatic choice under constraints) from the
// mesh's positions into *x, holding its area and volume.
SolveSummary MinimizeHoldingBoth(const TriangleMesh& mesh, int max_iterations,
                                 Eigen::Matrix3Xd* x) {
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions{});
  const std::vector<char> fixed(mesh.positions.cols(), 0);
  const ConstraintProjector projector(mesh.triangles, fixed, HoldBoth(mesh));
  SolverOptions options;
  options.solver = SolverKind::kPreconditionedLbfgs;
  StoppingRules rules;
  rules.max_iterations = max_iterations;
  *x = mesh.positions;
  return Minimize(energy, fixed, options, rules, x, &projector);
}

TEST(ConstrainedSolveTest, OblateSpheroidBecomesTheBiconcaveDiscocyte) {
  const TriangleMesh mesh = Spheroid(3, 0.62, /*oblate=*/true);
  const SurfaceConstraints targets = HoldBoth(mesh);
  Eigen::Matrix3Xd x;
  const SolveSummary summary = MinimizeHoldingBoth(mesh, 150, &x);
  const Measures m = Measure(x, mesh.triangles);
  EXPECT_NEAR(m.area / *targets.area, 1, 1e-8);
  EXPECT_NEAR(m.volume / *targets.volume, 1, 1e-8);
  EXPECT_LT(summary.final_W, 0.1 * summary.initial_W);
  double axis, largest;
  Thicknesses(x, &axis, &largest);
  // The start is thickest on the axis; the discocyte is dimpled there.
  Thicknesses(mesh.positions, &axis, &largest);
  EXPECT_NEAR(axis, largest, 1e-9);
  Thicknesses(x, &axis, &largest);
  EXPECT_LT(axis, 0.75 * largest) << axis << " " << largest;
  // The report.  (The Euler relation of a scale-invariant energy,
  // 3 p V = 2 sigma A, holds only at a constrained critical point, which
  // 150 iterations do not reach: it is not checked here.)
  ASSERT_TRUE(summary.constraints.has_value());
  EXPECT_LT(summary.constraints->relative_violation, 1e-8);
  EXPECT_LT(summary.constraints->multipliers.pressure, 0);  // deflated
}

TEST(ConstrainedSolveTest, ProlateSpheroidStaysProlate) {
  const TriangleMesh mesh = Spheroid(2, 0.8, /*oblate=*/false);
  Eigen::Matrix3Xd x;
  const SolveSummary summary = MinimizeHoldingBoth(mesh, 100, &x);
  EXPECT_LT(summary.final_W, summary.initial_W);
  EXPECT_LT(summary.constraints->relative_violation, 1e-8);
  const double length = x.row(2).maxCoeff() - x.row(2).minCoeff();
  const double width = x.row(0).maxCoeff() - x.row(0).minCoeff();
  EXPECT_GT(length, 1.5 * width);
}

TEST(ConstrainedSolveTest, EveryFlowStepHoldsAreaAndVolume) {
  for (const Integrator integrator :
       {Integrator::kSemiImplicit, Integrator::kBackwardEuler,
        Integrator::kPreconditionedGradient}) {
    const TriangleMesh mesh = Spheroid(1, 0.75, /*oblate=*/true);
    const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions{});
    const std::vector<char> fixed(mesh.positions.cols(), 0);
    const SurfaceConstraints targets = HoldBoth(mesh);
    const ConstraintProjector projector(mesh.triangles, fixed, targets);
    FlowOptions flow;
    flow.integrator = integrator;
    flow.dt = integrator == Integrator::kPreconditionedGradient ? 1e-3 : 1e-4;
    flow.adaptive_dt = true;
    if (integrator == Integrator::kBackwardEuler)
      flow.solver.solver = SolverKind::kLevenbergMarquardt;
    flow.constraints = &projector;
    double worst = 0;
    flow.snapshot_every = 1;
    flow.snapshot = [&](int, const Eigen::Matrix3Xd& x) {
      const Measures m = Measure(x, mesh.triangles);
      worst = std::max({worst, std::abs(m.area / *targets.area - 1),
                        std::abs(m.volume / *targets.volume - 1)});
    };
    StoppingRules rules;
    rules.max_iterations = 10;
    Eigen::Matrix3Xd x = mesh.positions;
    const SolveSummary summary = Flow(energy, fixed, flow, rules, &x);
    EXPECT_LT(summary.final_W, summary.initial_W) << IntegratorName(integrator);
    EXPECT_LT(worst, 1e-12) << IntegratorName(integrator);
    EXPECT_LT(summary.constraints->relative_violation, 1e-12);
  }
}

// A latitude-longitude sphere (poles of valence `num_lon`), squashed along
// z to the reduced volume 0.62.
TriangleMesh OblateUvSphere(int num_lat, int num_lon) {
  TriangleMesh mesh;
  const int n = 2 + (num_lat - 1) * num_lon;
  mesh.positions.resize(3, n);
  mesh.positions.col(0) = Eigen::Vector3d(0, 0, 1);
  mesh.positions.col(n - 1) = Eigen::Vector3d(0, 0, -1);
  const auto id = [&](int i, int j) {
    return 1 + (i - 1) * num_lon + (j % num_lon + num_lon) % num_lon;
  };
  for (int i = 1; i < num_lat; ++i) {
    const double theta = M_PI * i / num_lat;
    for (int j = 0; j < num_lon; ++j) {
      const double phi = 2 * M_PI * (j + 0.5 * (i % 2)) / num_lon;
      mesh.positions.col(id(i, j)) =
          Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                          std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < num_lon; ++j)
    faces.emplace_back(0, id(1, j), id(1, j + 1));
  for (int i = 1; i + 1 < num_lat; ++i) {
    for (int j = 0; j < num_lon; ++j) {
      if (i % 2 == 1) {
        faces.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        faces.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        faces.emplace_back(id(i, j), id(i + 1, j - 1), id(i + 1, j));
        faces.emplace_back(id(i, j), id(i + 1, j), id(i, j + 1));
      }
    }
  }
  for (int j = 0; j < num_lon; ++j)
    faces.emplace_back(n - 1, id(num_lat - 1, j + 1), id(num_lat - 1, j));
  mesh.triangles.resize(3, static_cast<int>(faces.size()));
  for (size_t f = 0; f < faces.size(); ++f) mesh.triangles.col(f) = faces[f];
  return ScaledToReducedVolume(mesh, 0.62, /*oblate=*/true);
}

TEST(ConstrainedSolveTest, TrialPointsFarFromTheConstraintsDoNotEndTheSolve) {
  // Its first preconditioned step is so long that the projection cannot
  // bring every trial point back; that used to end the solve in FAILURE at
  // iteration 0.
  Eigen::Matrix3Xd x;
  const SolveSummary summary =
      MinimizeHoldingBoth(OblateUvSphere(24, 48), 50, &x);
  EXPECT_NE(summary.termination, Termination::kFailure) << summary.message;
  EXPECT_LT(summary.final_W, 0.5 * summary.initial_W);
  EXPECT_LT(summary.constraints->relative_violation, 1e-8);
}

TEST(ConstrainedSolveTest, TrustRegionsAreRefused) {
  const TriangleMesh mesh = Spheroid(1, 0.8, /*oblate=*/true);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions{});
  const std::vector<char> fixed(mesh.positions.cols(), 0);
  const ConstraintProjector projector(mesh.triangles, fixed, HoldBoth(mesh));
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  Eigen::Matrix3Xd x = mesh.positions;
  EXPECT_THROW(Minimize(energy, fixed, options, {}, &x, &projector),
               OptionsError);
  EXPECT_FALSE(SolverTakesConstraints(SolverKind::kLevenbergMarquardt));
  EXPECT_TRUE(SolverTakesConstraints(SolverKind::kSemiImplicit));
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

TEST(ConePointContinuationTest, RadiiShrinkBySqrtTenToTheFloorThenZero) {
  const std::vector<double> radii = ConePointContinuationRadii(0.01);
  ASSERT_EQ(radii.size(), 6u);  // 1e-2 .. 1e-4 by sqrt(10), then W itself
  for (size_t k = 0; k + 1 < radii.size(); ++k)
    EXPECT_NEAR(radii[k], 0.01 * std::pow(10.0, -0.5 * k), 1e-15);
  EXPECT_EQ(radii.back(), 0);
}

// newton stops at a cone point of the red blood cell (ico3, v = 0.62, area
// and volume held); the continuation through the smoothed cones goes below
// it, holds the constraints, reports W itself, and numbers its trace on.
TEST(ConePointContinuationTest, NewtonGoesPastTheConePointsItStopsAt) {
  const TriangleMesh mesh = Spheroid(3, 0.62, /*oblate=*/true);
  const MeshTopology topology = BuildTopology(mesh);
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  const SurfaceConstraints targets = HoldBoth(mesh);
  const ConstraintProjector projector(mesh.triangles, fixed, targets);
  SolverOptions options;
  options.solver = SolverKind::kNewton;
  StoppingRules rules;
  rules.max_iterations = 60;
  Eigen::Matrix3Xd plain = mesh.positions;
  const WillmoreEnergy energy(topology, EnergyOptions());
  const SolveSummary alone =
      Minimize(energy, fixed, options, rules, &plain, &projector);
  Eigen::Matrix3Xd through = mesh.positions;
  const SolveSummary continued =
      MinimizeThroughConePoints(topology, EnergyOptions(), 0.03, fixed, options,
                                rules, &through, &projector);
  const double W = energy.Evaluate(through);
  EXPECT_EQ(continued.final_W, W);
  EXPECT_EQ(continued.initial_W, energy.Evaluate(mesh.positions));
  EXPECT_LT(W, alone.final_W - 0.05) << alone.final_W;
  const Measures m = Measure(through, mesh.triangles);
  EXPECT_NEAR(m.area / *targets.area, 1, 1e-8);
  EXPECT_NEAR(m.volume / *targets.volume, 1, 1e-8);
  for (size_t k = 1; k < continued.trace.size(); ++k)
    EXPECT_GT(continued.trace[k].iteration, continued.trace[k - 1].iteration);
  double axis, largest;
  Thicknesses(through, &axis, &largest);
  EXPECT_LT(axis, 0.75 * largest);
}

TEST(ConePointContinuationTest, SolversThatBuildTheirOwnCostsAreRefused) {
  const TriangleMesh mesh = Icosphere(1);
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  Eigen::Matrix3Xd x = mesh.positions;
  for (SolverKind kind :
       {SolverKind::kDogleg, SolverKind::kLbfgs, SolverKind::kSemiImplicit}) {
    SolverOptions options;
    options.solver = kind;
    EXPECT_THROW(
        MinimizeThroughConePoints(BuildTopology(mesh), EnergyOptions(), 0.01,
                                  fixed, options, StoppingRules(), &x),
        OptionsError);
  }
  SolverOptions newton;
  newton.solver = SolverKind::kNewton;
  for (double radius : {0.0, -1.0, 0.6}) {
    EXPECT_THROW(
        MinimizeThroughConePoints(BuildTopology(mesh), EnergyOptions(), radius,
                                  fixed, newton, StoppingRules(), &x),
        OptionsError);
  }
}

}  // namespace
}  // namespace willmore
