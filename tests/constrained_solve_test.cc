// Willmore surfaces at fixed area and volume: the red blood cell's
// discocyte from an oblate start, a prolate start that stays prolate, and
// the constraints held by every iterate of a flow.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(ConstrainedSolveTest, OblateSpheroidBecomesTheBiconcaveDiscocyte) {
  const TriangleMesh mesh = Spheroid(3, 0.62, /*oblate=*/true);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions{});
  const std::vector<char> fixed(mesh.positions.cols(), 0);
  const SurfaceConstraints targets = HoldBoth(mesh);
  const ConstraintProjector projector(mesh.triangles, fixed, targets);
  SolverOptions options;
  options.solver = SolverKind::kPreconditionedLbfgs;
  StoppingRules rules;
  rules.max_iterations = 150;
  Eigen::Matrix3Xd x = mesh.positions;
  const SolveSummary summary =
      Minimize(energy, fixed, options, rules, &x, &projector);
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
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions{});
  const std::vector<char> fixed(mesh.positions.cols(), 0);
  const ConstraintProjector projector(mesh.triangles, fixed, HoldBoth(mesh));
  SolverOptions options;
  options.solver = SolverKind::kPreconditionedLbfgs;
  StoppingRules rules;
  rules.max_iterations = 100;
  Eigen::Matrix3Xd x = mesh.positions;
  const SolveSummary summary =
      Minimize(energy, fixed, options, rules, &x, &projector);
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
