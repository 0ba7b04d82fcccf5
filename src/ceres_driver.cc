#include "ceres_driver.h"

#include <ceres/ordered_groups.h>
#include <glog/logging.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "nested_dissection.h"

namespace willmore {
namespace {

// The free vertices' parameter blocks grouped by the parts of a nested
// dissection (nested_dissection.h), the groups in elimination order; Ceres
// orders within each group by constrained minimum degree (CAMD).  One group
// per block would fix the order completely, but CAMD's time grows with the
// number of groups (prohibitively for the 122,886 one-coordinate blocks of
// the gradient equations on the 41k sphere).  graph_power 1: the per-term
// residuals' 3-blocks; 2: the gradient equations' one-coordinate blocks,
// x, then y, then z.
std::shared_ptr<ceres::ParameterBlockOrdering> NestedDissectionBlockOrdering(
    const WillmoreEnergy& energy, const std::vector<char>& fixed,
    int graph_power, Eigen::Matrix3Xd* positions) {
  std::vector<int> free_vertices;
  for (int v = 0; v < positions->cols(); ++v) {
    if (!fixed[v]) free_vertices.push_back(v);
  }
  const std::vector<std::vector<int>> parts =
      NestedDissectionParts(energy, *positions, free_vertices, graph_power);
  const int num_parts = static_cast<int>(parts.size());
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (int p = 0; p < num_parts; ++p) {
    for (int v : parts[p]) {
      if (graph_power == 1) {
        ordering->AddElementToGroup(positions->col(v).data(), p);
      } else {
        for (int c = 0; c < 3; ++c)
          ordering->AddElementToGroup(&(*positions)(c, v), c * num_parts + p);
      }
    }
  }
  return ordering;
}

}  // namespace

int Threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

void CopyCounts(const ceres::Solver::Summary& s, SolveSummary* summary) {
  summary->residual_evaluations += s.num_residual_evaluations;
  summary->jacobian_evaluations += s.num_jacobian_evaluations;
  summary->evaluation_time += s.residual_evaluation_time_in_seconds +
                              s.jacobian_evaluation_time_in_seconds;
  // Ceres reports -1 for solvers without a linear solve (line search).
  summary->linear_solver_time += std::max(0.0, s.linear_solver_time_in_seconds);
}

void SetTermination(ceres::TerminationType type, const std::string& message,
                    SolveSummary* summary) {
  // A stop of ours (target, time, signal) already named itself.
  if (type == ceres::USER_SUCCESS && summary->termination != Termination::kNone)
    return;
  switch (type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      summary->termination = Termination::kConvergence;
      break;
    case ceres::NO_CONVERGENCE:
      summary->termination = Termination::kNoConvergence;
      break;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      summary->termination = Termination::kFailure;
      break;
  }
  summary->message = message;
}

ceres::Solver::Options CeresSolverOptions(const SolverOptions& options,
                                          int max_iterations) {
  ceres::Solver::Options o;
  o.max_num_iterations = max_iterations;
  o.num_threads = Threads(options.num_threads);
  o.function_tolerance = options.function_tolerance;
  o.gradient_tolerance = options.gradient_tolerance;
  o.parameter_tolerance = 1e-14;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  switch (options.solver) {
    case SolverKind::kLevenbergMarquardt:
    case SolverKind::kDogleg:
      o.minimizer_type = ceres::TRUST_REGION;
      o.trust_region_strategy_type = options.solver == SolverKind::kDogleg
                                         ? ceres::DOGLEG
                                         : ceres::LEVENBERG_MARQUARDT;
      if (options.linear_solver == TrustRegionLinearSolver::kCgnr) {
        o.linear_solver_type = ceres::CGNR;
      } else {
        o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
        o.sparse_linear_algebra_library_type =
            options.sparse_backend == SparseBackend::kEigen
                ? ceres::EIGEN_SPARSE
                : ceres::SUITE_SPARSE;
      }
      break;
    case SolverKind::kLbfgs:
      o.minimizer_type = ceres::LINE_SEARCH;
      o.line_search_direction_type = ceres::LBFGS;
      break;
    case SolverKind::kBfgs:
      o.minimizer_type = ceres::LINE_SEARCH;
      o.line_search_direction_type = ceres::BFGS;
      break;
    case SolverKind::kNonlinearConjugateGradient:
      o.minimizer_type = ceres::LINE_SEARCH;
      o.line_search_direction_type = ceres::NONLINEAR_CONJUGATE_GRADIENT;
      o.nonlinear_conjugate_gradient_type = options.ncg_type;
      break;
    case SolverKind::kSteepestDescent:
      o.minimizer_type = ceres::LINE_SEARCH;
      o.line_search_direction_type = ceres::STEEPEST_DESCENT;
      break;
    default:
      LOG(FATAL) << SolverName(options.solver)
                 << " is not a ceres::Solver kind";
  }
  return o;
}

void SetFillReducingOrdering(const WillmoreEnergy& energy,
                             const std::vector<char>& fixed,
                             ResidualForm residual, Eigen::Matrix3Xd* positions,
                             ceres::Solver::Options* ceres_options) {
  // Ceres 2.1 honours the groups only with SuiteSparse (constrained AMD);
  // under EIGEN_SPARSE it orders by Eigen's AMD on the block Hessian and
  // ignores them, so the dissection would be computed for nothing there.
  if (ceres_options->minimizer_type != ceres::TRUST_REGION ||
      ceres_options->linear_solver_type != ceres::SPARSE_NORMAL_CHOLESKY ||
      ceres_options->sparse_linear_algebra_library_type != ceres::SUITE_SPARSE)
    return;
  ceres_options->linear_solver_ordering = NestedDissectionBlockOrdering(
      energy, fixed,
      /*graph_power=*/residual == ResidualForm::kGradient ? 2 : 1, positions);
}

void SolveWithCeres(ceres::Solver::Options ceres_options,
                    ceres::Problem* problem, Eigen::Matrix3Xd* positions,
                    ProgressTracker* tracker, SolveSummary* summary,
                    bool gradient_is_W) {
  TrackingCallback callback(tracker, positions, nullptr, /*cost_is_W=*/false,
                            gradient_is_W);
  if (tracker != nullptr) {
    ceres_options.update_state_every_iteration = true;
    ceres_options.callbacks.push_back(&callback);
  }
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(ceres_options, problem, &ceres_summary);
  VLOG(1) << ceres_summary.BriefReport() << "; seconds: preprocessor "
          << ceres_summary.preprocessor_time_in_seconds << ", residuals "
          << ceres_summary.residual_evaluation_time_in_seconds << ", jacobians "
          << ceres_summary.jacobian_evaluation_time_in_seconds
          << ", linear solver " << ceres_summary.linear_solver_time_in_seconds
          << ", minimizer " << ceres_summary.minimizer_time_in_seconds;
  CopyCounts(ceres_summary, summary);
  if (tracker != nullptr) {
    SetTermination(ceres_summary.termination_type, ceres_summary.message,
                   summary);
  }
}

}  // namespace willmore
