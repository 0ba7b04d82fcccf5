#include "willmore/cone_point_continuation.h"

#include <cmath>

#include "willmore/errors.h"
#include "willmore/minimizer.h"

namespace willmore {

bool SolverTakesKinkSmoothing(SolverKind kind) {
  return kind == SolverKind::kGradientLbfgs ||
         kind == SolverKind::kGradientNcg ||
         kind == SolverKind::kPreconditionedLbfgs ||
         kind == SolverKind::kPreconditionedNcg || kind == SolverKind::kNewton;
}

std::vector<double> ConePointContinuationRadii(double kink_radius) {
  std::vector<double> radii;
  // By powers, not repeated division, so that the floor itself is kept.
  for (int k = 0;; ++k) {
    const double r = kink_radius * std::pow(10.0, -0.5 * k);
    if (r < 1e-4 * (1 - 1e-9)) break;
    radii.push_back(r);
  }
  radii.push_back(0);
  return radii;
}

SolveSummary MinimizeThroughConePoints(
    const MeshTopology& topology, const EnergyOptions& energy_options,
    double kink_radius, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions, const ConstraintProjector* constraints) {
  if (!SolverTakesKinkSmoothing(options.solver)) {
    throw OptionsError(
        "the kink smoothing is minimised by gradient-lbfgs, gradient-ncg, "
        "preconditioned-lbfgs, preconditioned-ncg and newton, not by " +
        SolverName(options.solver));
  }
  if (!(kink_radius > 0 && kink_radius <= kMaxKinkRadius)) {
    throw OptionsError("the kink radius must lie in (0, " +
                       std::to_string(kMaxKinkRadius) + "] radians");
  }
  EnergyOptions stage_options = energy_options;
  stage_options.kink_radius = 0;
  const WillmoreEnergy plain(topology, stage_options);
  SolveSummary total;
  total.initial_W = plain.Evaluate(*positions);
  for (double radius : ConePointContinuationRadii(kink_radius)) {
    stage_options.kink_radius = radius;
    const WillmoreEnergy energy(topology, stage_options);
    const StoppingRules stage_rules = NextStageRules(rules, total);
    const SolveSummary stage =
        Minimize(energy, fixed, options, stage_rules, positions, constraints);
    AppendStage(stage, &total);
    // What ends the whole run: the caller, the clock, a failure, the
    // target, or the collapse guard (each stage's guard measures from its
    // own start, so going on would let the edge shrink further).
    if (stage.termination == Termination::kInterrupted ||
        stage.termination == Termination::kTimeLimit ||
        stage.termination == Termination::kFailure ||
        stage.termination == Termination::kTargetReached ||
        stage.termination == Termination::kEdgeCollapse) {
      break;
    }
  }
  total.final_W = plain.Evaluate(*positions);
  return total;
}

}  // namespace willmore
