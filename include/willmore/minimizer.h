// Static Willmore minimisation: every solver behind one call.
//
//   trust region (ceres::Solver on WillmoreProblem): Levenberg-Marquardt and
//     dogleg, with SPARSE_NORMAL_CHOLESKY (SuiteSparse or Eigen) or CGNR;
//   line search (ceres::Solver on the same Problem): LBFGS, BFGS (dense:
//     warned above 1000 unknowns), nonlinear CG, steepest descent;
//   ceres::GradientProblemSolver on the energy alone: LBFGS and nonlinear CG,
//     plain or preconditioned by the bi-Laplacian (bilaplace_preconditioner.h);
//   the paper's semi-implicit scheme, flowing to a steady state with an
//     adaptive dt (flow.h).
//
// lm and dogleg on the chord residual hand over to newton where their
// progress turns linear (SolverOptions::newton_hand_over; the summary's
// stages say where).
//
// Constrained vertices are held constant.  W in the summary is recomputed
// from the positions, and the best iterate is kept whatever the solver's
// ending.
#ifndef WILLMORE_MINIMIZER_H_
#define WILLMORE_MINIMIZER_H_

#include <string>
#include <vector>

#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// The solver that `auto` stands for (the command line's --solver=auto),
// chosen by measurement (docs/solvers.md): LBFGS in the
// bi-Laplace-preconditioned variables on a closed mesh with nothing held
// and no cocircular diamond (the fastest on ico4), dogleg on the
// chord residual anywhere else, since gradient methods stall at cone
// points (cocircular diamonds, free boundaries flattening out) where the
// trust region keeps going.
SolverKind AutomaticSolver(const WillmoreEnergy& energy,
                           const std::vector<char>& fixed,
                           const Eigen::Matrix3Xd& positions);

// With `constraints`, a constrained Willmore surface (surface_constraints.h):
// the positions are first projected onto the constraint set, and every
// iterate stays on it.  The semi-implicit flow takes steps along the
// tangential part of the gradient (flow.h); the gradient-problem solvers
// (gradient-*, preconditioned-*) minimise W(P(x)), P the projection, with
// the gradient's tangential part; newton takes its steps in the tangent
// space on the Lagrangian's Hessian (trust_region_newton.h).  Ceres' trust
// regions and line
// searches are refused (OptionsError): a constraint couples every vertex,
// and their normal equations would be dense.  summary.constraints reports
// the result's values and multipliers.
SolveSummary Minimize(const WillmoreEnergy& energy,
                      const std::vector<char>& fixed,
                      const SolverOptions& options, const StoppingRules& rules,
                      Eigen::Matrix3Xd* positions,
                      const ConstraintProjector* constraints = nullptr);

// True when the accepted records of `trace` show linear convergence: the
// last two decreases of W, the later more than a quarter of the earlier
// (superlinear convergence drives that ratio to zero).  lm on ico4 lowers
// W by 86.4, then 38.7: the hand-over comes after the second iteration.
bool ProgressTurnedLinear(const std::vector<IterationRecord>& trace);

// Whether Minimize holds area and volume constraints with `kind`.
bool SolverTakesConstraints(SolverKind kind);

// A gradient-driven solver can come to rest on cocircular diamonds, where
// W has a kink, and call it convergence.  Such an ending (W > 0 with
// singular diamonds that touch a vertex not held in `fixed`) is relabelled
// STALLED, with the count and a hint (Minimize does this itself).
void MarkStallsAtSingularDiamonds(const WillmoreEnergy& energy,
                                  const std::vector<char>& fixed,
                                  const SolverOptions& options,
                                  const Eigen::Matrix3Xd& positions,
                                  SolveSummary* summary);

// Gauss-Newton on the gradient equations (gradient_equations.h) can end in
// Ceres' CONVERGENCE at a minimum of |grad W| where grad W is not zero;
// such an ending (|grad W| above 1e-6 of its start) is relabelled STALLED
// (Minimize does this itself).
void MarkFalseConvergenceOfTheGradientEquations(SolveSummary* summary);

}  // namespace willmore

#endif  // WILLMORE_MINIMIZER_H_
