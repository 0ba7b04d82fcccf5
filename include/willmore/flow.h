// Discrete Willmore flow: backward Euler (Ceres), the paper's semi-implicit
// scheme, and forward Euler, with a fixed or adaptive time step.
//
// Backward Euler: each step minimises W(x) + |x - x_t|^2 / (2 dt) with a
//   Ceres solver on one WillmoreProblem with proximal terms, reused across
//   steps (the target and dt are read through pointers).
// Semi-implicit: (I/dt + K) dX = -grad W (semi_implicit.h).
// Forward Euler: X <- X - dt grad W.
// Preconditioned gradient: X <- X - dt A^{-2} grad W, A = I + kappa L: each
//   step costs one energy evaluation and two sparse triangular solves with a
//   factor computed once, and the noise's stiff modes no longer limit dt.
// Adaptive dt: double dt after a step that lowered W; otherwise reject the
// step, quarter dt and retry.  With a fixed dt the same control keeps every
// step below it (FlowOptions::step_control), or every step is taken.
#ifndef WILLMORE_FLOW_H_
#define WILLMORE_FLOW_H_

#include <functional>
#include <string>
#include <vector>

#include "willmore/flow_checkpoint.h"
#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/surface_constraints.h"

namespace willmore {

enum class Integrator {
  kBackwardEuler,
  kSemiImplicit,
  kForwardEuler,
  // Gradient flow of W in the metric A^2, A = I + kappa L (L the graph
  // Laplacian; bilaplace_preconditioner.h): X <- X - dt A^{-2} grad W with A
  // factorised once.  The L^2 flow on the smooth modes, preconditioned on
  // the noise.
  kPreconditionedGradient,
};

std::string IntegratorName(Integrator integrator);
bool ParseIntegrator(const std::string& text, Integrator* integrator);

struct FlowOptions {
  Integrator integrator = Integrator::kSemiImplicit;
  double dt = 1e-2;
  bool adaptive_dt = false;
  // With a fixed dt: a step that does not lower W is rejected and retried
  // at a quarter of its dt, which then doubles after each accepted step, up
  // to dt again.  Willmore flow is a gradient flow, and a step that raises
  // W has outrun the scheme: the semi-implicit step's frozen K took
  // data/spot.obj from W 570.6 to 8204 in its first step at dt = 0.01, and
  // the ten steps of `flow`'s defaults ended at 11964, so the flow returned
  // its input unchanged.  false: every step is taken.
  bool step_control = true;
  // Backward Euler's inner solver (a Ceres trust-region or line-search
  // kind) and the semi-implicit linear solver.
  SolverOptions solver;
  int inner_iterations = 50;
  // kappa of the preconditioned gradient flow (dimensionless): 3 was the
  // best of 1, 3 and 10 on the bunny (W 4744 -> 504, 415, 390 in 100 steps;
  // 10 grew it by 0.6%, 3 kept its size).
  double metric_strength = 3;
  // Relative cost decrease at which an inner backward-Euler solve stops.
  double inner_function_tolerance = 1e-10;
  // A flow to a steady state (minimisation) stops when an accepted step
  // lowers W by less than this, relatively; 0 never stops early.
  double steady_state_tolerance = 0;
  // Called after every `snapshot_every`-th accepted step.
  int snapshot_every = 0;
  std::function<void(int step, const Eigen::Matrix3Xd& positions)> snapshot;
  // Called with the whole state after every `checkpoint_every`-th step
  // (accepted or not); resuming from that state continues identically.
  int checkpoint_every = 0;
  std::function<void(const FlowState& state, const Eigen::Matrix3Xd& positions)>
      checkpoint;
  // Start from this state (and the positions given to Flow) instead of
  // step 0; rules.max_iterations still counts from step 0.
  const FlowState* resume = nullptr;
  // Holds the area or volume (surface_constraints.h): each step moves along
  // the gradient's part tangent to the constraints (the semi-implicit,
  // forward Euler and preconditioned steps) and its result is projected
  // back onto them (every integrator), so every iterate meets them.
  const ConstraintProjector* constraints = nullptr;
};

// rules.max_iterations is the number of steps (accepted or rejected).
SolveSummary Flow(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                  const FlowOptions& options, const StoppingRules& rules,
                  Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_FLOW_H_
