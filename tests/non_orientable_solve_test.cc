// Minimisation and flow on meshes that cannot be oriented.
#include <gtest/gtest.h>

#include "willmore/flow.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

TEST(NonOrientableSolveTest, KleinBottleIsMinimisedWithWFalling) {
  const TriangleMesh klein = KleinBottle(3, 24, 12);
  const WillmoreEnergy energy(BuildTopology(klein), EnergyOptions{});
  const std::vector<char> fixed(klein.num_vertices(), 0);
  Eigen::Matrix3Xd x = klein.positions;
  SolverOptions options;
  options.solver = AutomaticSolver(energy, fixed, x);
  StoppingRules rules;
  rules.max_iterations = 100;
  const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
  EXPECT_LT(summary.final_W, 0.5 * summary.initial_W)
      << summary.initial_W << " -> " << summary.final_W;
  EXPECT_NEAR(energy.Evaluate(x), summary.final_W, 1e-9 * summary.final_W);
}

TEST(NonOrientableSolveTest, MoebiusStripFlowsWithItsBoundaryHeld) {
  const TriangleMesh strip = MoebiusStrip(24, 4, 0.3);
  const MeshTopology topology = BuildTopology(strip);
  const WillmoreEnergy energy(topology, EnergyOptions{});
  // Hold the boundary loop only: the middle row moves.
  std::vector<char> fixed(strip.num_vertices(), 0);
  for (int v : topology.boundary_loops[0]) fixed[v] = 1;
  Eigen::Matrix3Xd x = strip.positions;
  for (const Integrator integrator :
       {Integrator::kSemiImplicit, Integrator::kBackwardEuler}) {
    FlowOptions flow;
    flow.integrator = integrator;
    flow.dt = 1e-3;
    flow.adaptive_dt = true;
    if (integrator == Integrator::kBackwardEuler)
      flow.solver.solver = SolverKind::kLevenbergMarquardt;
    StoppingRules rules;
    rules.max_iterations = 10;
    Eigen::Matrix3Xd y = x;
    const SolveSummary summary = Flow(energy, fixed, flow, rules, &y);
    EXPECT_LT(summary.final_W, summary.initial_W) << IntegratorName(integrator);
    for (int v = 0; v < strip.num_vertices(); ++v) {
      if (fixed[v]) {
        EXPECT_EQ(y.col(v), x.col(v));
      }
    }
  }
}

}  // namespace
}  // namespace willmore
