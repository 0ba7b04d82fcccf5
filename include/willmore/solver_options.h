// The solvers' names and options, shared by the static minimisation
// (minimizer.h) and the time integrators (flow.h).
#ifndef WILLMORE_SOLVER_OPTIONS_H_
#define WILLMORE_SOLVER_OPTIONS_H_

#include <ceres/types.h>

#include <string>
#include <vector>

#include "willmore/semi_implicit.h"
#include "willmore/willmore_energy.h"
#include "willmore/willmore_problem.h"

namespace willmore {

enum class SolverKind {
  kLevenbergMarquardt,
  kDogleg,
  kLbfgs,
  kBfgs,
  kNonlinearConjugateGradient,
  kSteepestDescent,
  kGradientLbfgs,  // GradientProblemSolver
  kGradientNcg,    // GradientProblemSolver
  // GradientProblemSolver in the variables of bilaplace_preconditioner.h.
  kPreconditionedLbfgs,
  kPreconditionedNcg,
  kSemiImplicit,
  // Trust-region Newton on the exact Hessian (src/trust_region_newton.h).
  kNewton,
};

// lm, dogleg, lbfgs, bfgs, ncg, steepest, gradient-lbfgs, gradient-ncg,
// preconditioned-lbfgs, preconditioned-ncg, semi-implicit, newton.
std::string SolverName(SolverKind kind);
bool ParseSolver(const std::string& text, SolverKind* kind);
std::vector<std::string> SolverNames();
bool IsCeresProblemSolver(
    SolverKind kind);  // Ceres' trust region or line search
bool IsTrustRegionSolver(SolverKind kind);  // lm or dogleg

enum class TrustRegionLinearSolver { kSparseNormalCholesky, kCgnr };
enum class SparseBackend { kSuiteSparse, kEigen };

struct SolverOptions {
  SolverKind solver = SolverKind::kSemiImplicit;
  ResidualForm residual = ResidualForm::kChord;
  // lm and dogleg on the chord residual (minimizer.h's Minimize), on a
  // closed mesh with nothing held: hand over to newton on the exact Hessian
  // where the chord residual's progress turns linear, and back to the trust
  // region if newton stalls on a cone point.  The chord residual is robust
  // far from a solution and goes past kinks, but converges linearly: on
  // ico4, 200 lm iterations left W at 2.4e-3.  Restorations and free
  // boundaries, where the trust region's passing of kinks is what wins,
  // keep it throughout.  false: the trust region alone.
  bool newton_hand_over = true;
  TrustRegionLinearSolver linear_solver =
      TrustRegionLinearSolver::kSparseNormalCholesky;
  SparseBackend sparse_backend = SparseBackend::kSuiteSparse;
  SemiImplicitLinearSolver semi_implicit_solver =
      SemiImplicitLinearSolver::kLdlt;
  // 0: the hardware's thread count.
  int num_threads = 0;
  // First dt of the semi-implicit scheme's flow to a steady state, in units
  // of the squared mean length of the interior edges.  The step scales like
  // length^2 (K ~ 1/length^2, grad W ~ 1/length), so a relative dt makes the
  // minimisation scale-equivariant: the mesh scaled by s gives the result
  // scaled by s.  2 is dt = 0.0086 on ico4.
  double relative_initial_dt = 2.0;
  // Relative decrease of W below which a solver has converged.
  double function_tolerance = 1e-14;
  double gradient_tolerance = 1e-12;
  // mu of the bi-Laplace preconditioner, in units of 1 / h^2.
  double preconditioner_shift = 1e-4;
  // The pairs of vectors LBFGS keeps (lbfgs, gradient-lbfgs,
  // preconditioned-lbfgs), 16 bytes a variable each; 0: LbfgsRank's choice.
  int lbfgs_rank = 0;
  // LBFGS's first inverse Hessian scaled by an estimate of the curvature
  // along the last step (Ceres' approximate-eigenvalue scaling; Nocedal and
  // Wright, (6.20)) instead of the identity.  Faster to W's minimum
  // (tools/evolver_benchmark, 2026-12-18: ico4 in 9 preconditioned-lbfgs
  // iterations instead of 30, and 78 gradient-lbfgs ones instead of 1903;
  // the noisy 41k sphere to its target in 16 iterations and 0.38 s instead
  // of 50 and 0.92 s, gradient-lbfgs in 2.0 s instead of 48 s), but off by
  // default: `minimize` on the elephant then lowers W to 85.3 by thinning
  // its triangles to 0.99 degrees without an edge collapsing (134.1 with
  // 15.2 degrees without it), and the red blood cell's to 2.4 degrees
  // (5.3).
  bool lbfgs_eigenvalue_scaling = false;
  // Nonlinear CG update (ncg, gradient-ncg).
  ceres::NonlinearConjugateGradientType ncg_type = ceres::FLETCHER_REEVES;
};

// From this many variables (20,000 free vertices, where the bi-Laplace
// preconditioner turns to multigrid) LbfgsRank gives preconditioned-lbfgs 10
// pairs instead of Ceres' 20.  Their memory is 16 x rank bytes a variable:
// at rank 20 it was the second part of the default minimize's peak resident
// set at 655k vertices (0.63 GB of 1.93 GB, 25 iterations).  And each pair
// costs LBFGS's inverse-Hessian product time: with the multigrid V-cycle
// (three sweeps) the noisy 41k sphere reaches its target in 56 iterations
// and 2.2 s at rank 10, 55 and 2.6 s at 20, 76 and 2.7 s at 5
// (tools/solver_benchmark).
inline constexpr int kSmallerLbfgsFromUnknowns = 60000;

// options.lbfgs_rank if > 0; else 10 for preconditioned-lbfgs from
// kSmallerLbfgsFromUnknowns variables, and 20 (Ceres' default) otherwise.
int LbfgsRank(const SolverOptions& options, int num_variables);

// The squared mean length of the interior edges (the unit of
// SolverOptions::relative_initial_dt).
double MeanInteriorEdgeLengthSquared(const WillmoreEnergy& energy,
                                     const Eigen::Matrix3Xd& positions);

}  // namespace willmore

#endif  // WILLMORE_SOLVER_OPTIONS_H_
