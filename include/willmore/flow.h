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
  // Once the smallest angle of the triangles at a free vertex has fallen
  // below relax_below times the input's, each accepted step is followed by
  // relax_iterations rounds of RelaxTangentially (tangential_relaxation.h,
  // step 0.5) on the mesh with these triangles, then the projection back
  // onto the constraints; null or 0 rounds: none.  The tangent planes come
  // from the normals of each vertex's star, oriented on its own, so a mesh
  // that cannot be oriented (a Klein bottle) relaxes too.
  // W sees circles, not lengths, and the flow lowers it by sliding vertices
  // along the surface until triangles degenerate: `flow`'s defaults (10
  // semi-implicit steps at dt 0.01) took the elephant's smallest angle from
  // 30.0 to 6.7 degrees (W 1064.3 -> 696.7); relaxed from where it fell
  // below 15, it ends at 18.7 degrees and W 515.1, and configs/pipe.flags at
  // 11.7 degrees and W 33.04 against 0.89 and 34.65 (docs/usage.md).
  // Relaxing every step from the start evens the triangles out more but
  // raises the sampling part of W (the pipe's W 59.5), so it waits.  Under
  // backward Euler, each step nearly a minimisation, the relaxation once
  // begun also bounds the steps: each inner solve ends before a triangle at
  // a free vertex falls below kSoundAngleFraction of the input's smallest
  // angle (solve_summary.h), and the relaxation follows.  Measured (`flow
  // --integrator=backward-euler --steps=200`): the elephant, which ended at
  // the collapse guard after 16 steps (64.7 s, W 466.5, 0.84 degrees
  // against the input's 30.0), runs its 200 steps in 24.3 s and returns
  // W 365.7 at 13.4 degrees; bob_small, which ended at the guard after 190
  // (43.6 s, W 44.37, 5.1 degrees against 6.6), W 42.99 at 3.5 (33.4 s).
  // configs/torus.flags never relaxes and is unchanged (W 44.51).  Bounding
  // the steps from the first changed that one: a transient dip to 9.9
  // degrees in its first step stopped it, and it ended at W 54.3.  A mesh
  // that cannot be oriented relaxes as the others do: the figure-8 Klein
  // bottle, which had no relaxation and so no floor, ended at the collapse
  // guard after 5 steps at 0.38 degrees (17.6 in the input) and now runs its
  // 200 to W 216.2 at 9.3 degrees; data/moebius.off, at the guard at 0.26
  // degrees (33.5), to W 14.22 at 17.0.
  const Eigen::Matrix3Xi* relax_triangles = nullptr;
  int relax_iterations = 3;
  double relax_below = 0.5;
};

// rules.max_iterations is the number of steps (accepted or rejected).
SolveSummary Flow(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                  const FlowOptions& options, const StoppingRules& rules,
                  Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_FLOW_H_
