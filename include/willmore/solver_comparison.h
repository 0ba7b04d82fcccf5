// Every requested solver from the same start with the same stopping rules:
// the engine of `willmore compare`.
#ifndef WILLMORE_SOLVER_COMPARISON_H_
#define WILLMORE_SOLVER_COMPARISON_H_

#include <string>
#include <vector>

#include "willmore/flow.h"
#include "willmore/minimizer.h"

namespace willmore {

// One run: a minimizer.h solver, or backward Euler (Ceres LM steps with an
// adaptive dt from SolverOptions::relative_initial_dt, flowing to a steady
// state).  `residual` applies to the Ceres kinds and backward Euler.
struct ComparisonRunSpec {
  std::string name;  // a SolverName, or "backward-euler"
  ResidualForm residual = ResidualForm::kChord;
  bool uses_residual = false;
};

struct ComparisonRun {
  ComparisonRunSpec spec;
  SolveSummary summary;
  // Wall time of the first recorded iterate with W <= rules.target_W, or
  // -1 where none reached it.
  double time_to_target = -1;
};

// The solver names `compare` accepts: SolverNames() and backward-euler.
std::vector<std::string> ComparisonSolverNames();

// Runs the spec (false if the name is unknown).  `options` supplies
// everything but the solver kind and residual.
bool RunComparison(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                   const Eigen::Matrix3Xd& start, const SolverOptions& options,
                   const StoppingRules& rules, const ComparisonRunSpec& spec,
                   ComparisonRun* run, Eigen::Matrix3Xd* result);

}  // namespace willmore

#endif  // WILLMORE_SOLVER_COMPARISON_H_
