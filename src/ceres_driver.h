// The Ceres driver behind the static minimisation and backward Euler: the
// ceres::Solver options for a solver kind, the fill-reducing order of the
// trust region's normal equations, and a solve recorded iteration by
// iteration.  Internal: used by minimizer.cc and flow.cc.
#ifndef WILLMORE_CERES_DRIVER_H_
#define WILLMORE_CERES_DRIVER_H_

#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <functional>
#include <string>
#include <vector>

#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// Records every Ceres iteration from the positions Ceres has just written.
class TrackingCallback : public ceres::IterationCallback {
 public:
  // With `cost_is_W` the solver's cost is W itself (GradientProblemSolver
  // on the energy), so the record takes it instead of re-evaluating.
  // Without `gradient_is_W` (preconditioned variables) |grad W| is
  // recomputed too.
  // `known`, if set, may supply W and |grad W| of the synced state (it
  // returns false when it cannot).
  TrackingCallback(ProgressTracker* tracker, Eigen::Matrix3Xd* positions,
                   std::function<void()> sync = nullptr, bool cost_is_W = false,
                   bool gradient_is_W = true,
                   std::function<bool(double* known)> known = nullptr)
      : tracker_(tracker),
        positions_(positions),
        sync_(std::move(sync)),
        cost_is_W_(cost_is_W),
        gradient_is_W_(gradient_is_W),
        known_(std::move(known)) {}

  // A solve run in rounds (the constrained gradient solvers restart from
  // the projected state) numbers its records on from `offset`, and skips
  // each later round's iteration 0, the state the round before ended in.
  void StartRound(int offset) {
    offset_ = offset;
    skip_start_ = true;
  }
  int last_iteration() const { return last_iteration_; }

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& s) override {
    if (skip_start_ && s.iteration == 0) return ceres::SOLVER_CONTINUE;
    last_iteration_ = offset_ + s.iteration;
    if (sync_) sync_();
    const double step = s.step_size > 0 ? s.step_size : s.trust_region_radius;
    const bool accepted = s.iteration == 0 || s.step_is_successful;
    double known[2] = {s.cost, s.gradient_norm};
    if (known_ && known_(known)) {
      return tracker_->Record(last_iteration_, *positions_, step, accepted,
                              known)
                 ? ceres::SOLVER_CONTINUE
                 : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    // Ceres' cost is W up to a constant, so its gradient is W's (over the
    // free vertices); W itself is recomputed from the positions.
    return tracker_->Record(last_iteration_, *positions_, step, accepted,
                            cost_is_W_ ? known : nullptr,
                            gradient_is_W_ ? &s.gradient_norm : nullptr)
               ? ceres::SOLVER_CONTINUE
               : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

 private:
  ProgressTracker* tracker_;
  Eigen::Matrix3Xd* positions_;
  std::function<void()> sync_;
  bool cost_is_W_;
  bool gradient_is_W_;
  std::function<bool(double* known)> known_;
  int offset_ = 0;
  bool skip_start_ = false;
  int last_iteration_ = 0;
};

// The thread count for `requested` (0: the hardware's).
int Threads(int requested);

// Adds a Ceres summary's evaluation counts and timings to `summary`.
void CopyCounts(const ceres::Solver::Summary& s, SolveSummary* summary);

// The termination of a Ceres ending, unless a stop of ours already named
// itself.
void SetTermination(ceres::TerminationType type, const std::string& message,
                    SolveSummary* summary);

// The ceres::Solver::Options for a trust-region or line-search kind.
ceres::Solver::Options CeresSolverOptions(const SolverOptions& options,
                                          int max_iterations);

// For the trust region's SPARSE_NORMAL_CHOLESKY over SuiteSparse: groups the
// problem's parameter blocks (those of WillmoreProblem, or of
// GradientEquationProblem for `residual` kGradient) by a nested dissection of
// the mesh (nested_dissection.h), which halves the factorisation time against
// Ceres' own AMD order (docs/usage.md, "The trust region's sparse
// Cholesky").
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

#endif  // WILLMORE_CERES_DRIVER_H_
