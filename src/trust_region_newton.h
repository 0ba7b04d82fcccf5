// Newton's method on the exact Hessian (willmore_hessian.h), in a trust
// region: --solver=newton.
//
// Each iteration assembles H and solves the trust-region subproblem
//
//   min_p  g^T p + p^T (H + lambda M) p / 2   subject to  |p|_M <= radius
//
// by Steihaug's truncated conjugate gradients, preconditioned by the
// bi-Laplacian M = A^2 of bilaplace_preconditioner.h (W's Hessian behaves
// like it on the normal modes), in M's norm.  CG stops at the radius, at
// a direction of non-positive curvature (the Hessian is indefinite far
// from a minimum), or when the residual has fallen by the forcing factor
// min(1/2, |g| / |g_0|), which makes the convergence quadratic near a
// critical point.  The ratio of actual to predicted decrease (of the model
// without lambda) accepts or rejects the step and resizes the radius.
//
// The regularisation lambda = factor h |g|_rms (h the mean edge length,
// |g|_rms the root mean square of grad W a vertex: dimensionless, and
// scale-invariant like W) vanishes at a critical point, so it keeps the
// quadratic convergence (as the Levenberg-Marquardt parameter
// proportional to the residual does for degenerate zeros, Yamashita and
// Fukushima 2001), and it is what makes Newton converge on spheres: at
// W = 0 every sphere-inscribed Delaunay mesh is a minimum, H is singular
// along that whole manifold (sliding the vertices on the sphere), and
// without lambda the steps run along it, where the model is flat and W
// is not.  The Moebius generators need nothing: grad W is orthogonal to
// them at every point, so CG, started at zero, never asks H to resolve them.
//
// Roundoff.  W is a sum of W_v = (sum of beta) - 2 pi, so it is known only
// to about 1e-15 |V|, while grad W keeps its relative accuracy: once the
// model predicts a decrease below that floor, a step is accepted when it
// lowers |grad W| instead (Newton's method on grad W = 0), and the best
// iterate is judged within that floor.
//
// Like every method driven by the gradient, Newton comes to rest at a
// cocircular diamond's kink: the trust region then shrinks a millionfold
// with |grad W| still large, and the ending is STALLED; the chord
// residual's trust regions pass those.
#ifndef WILLMORE_TRUST_REGION_NEWTON_H_
#define WILLMORE_TRUST_REGION_NEWTON_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/surface_constraints.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct NewtonStatistics {
  int iterations = 0;
  int conjugate_gradient_iterations = 0;
  int negative_curvature_steps = 0;
  double hessian_time = 0;
  double linear_solver_time = 0;
};

// Minimises W over the vertices not held in `fixed`, from and into
// `positions`, recording every iteration in `tracker` and setting the
// summary's termination.  With `constraints` (area, volume), `positions`
// must meet them: the steps are taken in their tangent space (CG with the
// projected preconditioner) on the Hessian of the Lagrangian
// W + sigma A - p V at the current multipliers, each trial point is
// projected back onto them, and |grad W| in the trace is the tangential
// part.
NewtonStatistics MinimizeByNewton(
    const WillmoreEnergy& energy, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules,
    ProgressTracker* tracker, Eigen::Matrix3Xd* positions,
    SolveSummary* summary, const ConstraintProjector* constraints = nullptr);

}  // namespace willmore

#endif  // WILLMORE_TRUST_REGION_NEWTON_H_
