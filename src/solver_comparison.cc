#include "willmore/solver_comparison.h"

namespace willmore {

std::vector<std::string> ComparisonSolverNames() {
  std::vector<std::string> names = SolverNames();
  names.push_back("backward-euler");
  return names;
}

bool RunComparison(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                   const Eigen::Matrix3Xd& start, const SolverOptions& options,
                   const StoppingRules& rules, const ComparisonRunSpec& spec,
                   ComparisonRun* run, Eigen::Matrix3Xd* result) {
  run->spec = spec;
  *result = start;
  SolverOptions o = options;
  o.residual = spec.residual;
  if (spec.name == "backward-euler") {
    FlowOptions flow;
    flow.integrator = Integrator::kBackwardEuler;
    o.solver = SolverKind::kLevenbergMarquardt;
    flow.solver = o;
    flow.dt =
        o.relative_initial_dt * MeanInteriorEdgeLengthSquared(energy, start);
    flow.adaptive_dt = true;
    flow.steady_state_tolerance = o.function_tolerance;
    run->summary = Flow(energy, fixed, flow, rules, result);
  } else {
    if (!ParseSolver(spec.name, &o.solver)) return false;
    run->summary = Minimize(energy, fixed, o, rules, result);
  }
  run->time_to_target = -1;
  for (const IterationRecord& record : run->summary.trace) {
    if (record.W <= rules.target_W) {
      run->time_to_target = record.wall_time;
      break;
    }
  }
  return true;
}

}  // namespace willmore
