// A Willmore surface from a mesh, as `willmore minimize` and
// willmore::Minimize (willmore.h) compute it: the choice among the
// constrained solve, the continuation through cone points and the solve
// over the free region that relaxes where the collapse guard stops it.
#ifndef WILLMORE_SURFACE_MINIMIZATION_H_
#define WILLMORE_SURFACE_MINIMIZATION_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/mesh.h"
#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/surface_constraints.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct SurfaceMinimization {
  // Area and volume held: the whole mesh is solved, every iterate on them.
  SurfaceConstraints targets;
  // > 0: through cone points by continuation (cone_point_continuation.h).
  double kink_radius = 0;
  // Otherwise, over the free region, relaxing tangentially where the
  // collapse guard stops the solve, at most this many times
  // (tangential_relaxation.h).
  int relax_rounds = 100;
};

// The solver `auto` stands for under `how`: newton with a kink radius,
// preconditioned-lbfgs under constraints, AutomaticSolver (minimizer.h)
// otherwise.
SolverKind AutomaticSolverFor(const SurfaceMinimization& how,
                              const WillmoreEnergy& energy,
                              const std::vector<char>& fixed,
                              const Eigen::Matrix3Xd& positions);

// Minimises W over the free vertices of `mesh` at `positions` as `how`
// says, with `solver`; W in the summary is W itself.  Throws OptionsError
// for options that cannot be used together.
SolveSummary MinimizeSurface(
    const TriangleMesh& mesh, const MeshTopology& topology,
    const WillmoreEnergy& energy, const EnergyOptions& energy_options,
    const std::vector<char>& fixed, const SolverOptions& solver,
    const StoppingRules& rules, const SurfaceMinimization& how,
    Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_SURFACE_MINIMIZATION_H_
