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
// Constrained vertices are held constant.  W in the summary is recomputed
// from the positions, and the best iterate is kept whatever the solver's
// ending.
#ifndef WILLMORE_MINIMIZER_H_
#define WILLMORE_MINIMIZER_H_

#include <ceres/solver.h>

#include <string>
#include <vector>

#include "willmore/semi_implicit.h"
#include "willmore/solve_summary.h"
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
};

// lm, dogleg, lbfgs, bfgs, ncg, steepest, gradient-lbfgs, gradient-ncg,
// preconditioned-lbfgs, preconditioned-ncg, semi-implicit.
std::string SolverName(SolverKind kind);
bool ParseSolver(const std::string& text, SolverKind* kind);
std::vector<std::string> SolverNames();
bool IsCeresProblemSolver(SolverKind kind);  // trust region or line search
bool IsTrustRegionSolver(SolverKind kind);   // lm or dogleg

enum class TrustRegionLinearSolver { kSparseNormalCholesky, kCgnr };
enum class SparseBackend { kSuiteSparse, kEigen };

struct SolverOptions {
  SolverKind solver = SolverKind::kSemiImplicit;
  ResidualForm residual = ResidualForm::kChord;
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
  // Nonlinear CG update (ncg, gradient-ncg).
  ceres::NonlinearConjugateGradientType ncg_type = ceres::FLETCHER_REEVES;
};

// The solver that `auto` stands for (the command line's --solver=auto),
// chosen by measurement (docs/solvers.md): LBFGS in the
// bi-Laplace-preconditioned variables on a closed mesh with nothing held
// and no cocircular diamond (ico4 to W < 1e-7 in 0.06 s), dogleg on the
// chord residual anywhere else, since gradient methods stall at cone
// points (cocircular diamonds, free boundaries flattening out) where the
// trust region keeps going.
SolverKind AutomaticSolver(const WillmoreEnergy& energy,
                           const std::vector<char>& fixed,
                           const Eigen::Matrix3Xd& positions);

SolveSummary Minimize(const WillmoreEnergy& energy,
                      const std::vector<char>& fixed,
                      const SolverOptions& options, const StoppingRules& rules,
                      Eigen::Matrix3Xd* positions);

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

// The squared mean length of the interior edges (the unit of
// SolverOptions::relative_initial_dt).
double MeanInteriorEdgeLengthSquared(const WillmoreEnergy& energy,
                                     const Eigen::Matrix3Xd& positions);

// The ceres::Solver::Options for a trust-region or line-search kind.
ceres::Solver::Options CeresSolverOptions(const SolverOptions& options,
                                          int max_iterations);

// For the trust region's SPARSE_NORMAL_CHOLESKY over SuiteSparse: groups the
// problem's parameter blocks (those of WillmoreProblem, or of
// GradientEquationProblem for `residual` kGradient) by a nested dissection of
// the mesh (nested_dissection.h), which halves the factorisation time against
// Ceres' own AMD order (41k sphere: 9.7 s against 19.1 s for two LM steps).
// Leaves any other kind of options alone, EIGEN_SPARSE included: Ceres 2.1
// orders that backend by Eigen's AMD whatever the groups say.
void SetFillReducingOrdering(const WillmoreEnergy& energy,
                             const std::vector<char>& fixed,
                             ResidualForm residual, Eigen::Matrix3Xd* positions,
                             ceres::Solver::Options* ceres_options);

// Runs ceres::Solve on `problem` (whose parameter blocks point into
// `positions`), recording every iteration in `tracker`; fills the summary's
// evaluation counts, timings and termination.  `gradient_is_W`: Ceres'
// gradient is W's (else |grad W| is recomputed for the record).
void SolveWithCeres(ceres::Solver::Options ceres_options,
                    ceres::Problem* problem, Eigen::Matrix3Xd* positions,
                    ProgressTracker* tracker, SolveSummary* summary,
                    bool gradient_is_W = true);

}  // namespace willmore

#endif  // WILLMORE_MINIMIZER_H_
