// Minimising W through its cone points by continuation in the kink
// smoothing (diamond_angle.h, EnergyOptions::kink_radius).
//
// Where a minimiser keeps diamonds cocircular, W has a cone point there and
// the gradient-driven solvers and Newton stall: the red blood cell at fixed
// area and volume (data/oblate-062.off) stops at W = 25.92 under newton,
// with a diamond at beta = 4e-5.  Smoothing each cone within a radius r
// lets them move on, but the smoothed energy has its own minimiser, up to
// about 3 r / 8 a cocircular diamond away from W's; so the radius shrinks,
// each stage starting from the last one's result, and the last stage
// minimises W itself.  Measured (docs/solvers.md): the red blood cell under
// newton reaches W = 24.41 from r = 0.03, against 24.84 for 1000
// preconditioned-lbfgs iterations.
#ifndef WILLMORE_CONE_POINT_CONTINUATION_H_
#define WILLMORE_CONE_POINT_CONTINUATION_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/surface_constraints.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// Whether Minimize with `kind` sees the energy only through
// WillmoreEnergy::Evaluate and WillmoreHessian, and so minimises the
// smoothed energy (the gradient-problem solvers and newton; the
// Ceres problems, lbfgs, lm and dogleg, build their own cost functions,
// and semi-implicit its own operator).
bool SolverTakesKinkSmoothing(SolverKind kind);

// The radii of the continuation from `kink_radius` (0 < r <=
// kMaxKinkRadius): each sqrt(10) times smaller than the last, while at
// least 1e-4, then 0 (W itself).
std::vector<double> ConePointContinuationRadii(double kink_radius);

// Minimize (minimizer.h) on the energy of `topology` with `energy_options`
// smoothed at each radius of ConePointContinuationRadii(kink_radius) in
// turn, each stage under `rules` from the last one's result.  The trace
// holds the stages' records in turn, numbered on, each with the energy its
// stage minimised; initial_W and final_W are W's own, the termination and
// message the last stage's.  Throws OptionsError for a solver that does not
// take the smoothing or a radius out of range.
SolveSummary MinimizeThroughConePoints(
    const MeshTopology& topology, const EnergyOptions& energy_options,
    double kink_radius, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions,
    const ConstraintProjector* constraints = nullptr);

}  // namespace willmore

#endif  // WILLMORE_CONE_POINT_CONTINUATION_H_
