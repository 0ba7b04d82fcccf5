#include "willmore/surface_minimization.h"

#include <optional>

#include "willmore/cone_point_continuation.h"
#include "willmore/errors.h"
#include "willmore/minimizer.h"
#include "willmore/tangential_relaxation.h"

namespace willmore {

SolverKind AutomaticSolverFor(const SurfaceMinimization& how,
                              const WillmoreEnergy& energy,
                              const std::vector<char>& fixed,
                              const Eigen::Matrix3Xd& positions) {
  if (how.kink_radius > 0) return SolverKind::kNewton;
  if (!how.targets.empty()) return SolverKind::kPreconditionedLbfgs;
  return AutomaticSolver(energy, fixed, positions);
}

SolveSummary MinimizeSurface(
    const TriangleMesh& mesh, const MeshTopology& topology,
    const WillmoreEnergy& energy, const EnergyOptions& energy_options,
    const std::vector<char>& fixed, const SolverOptions& solver,
    const StoppingRules& rules, const SurfaceMinimization& how,
    Eigen::Matrix3Xd* positions) {
  // The area and volume are global: the whole mesh is solved.
  std::optional<ConstraintProjector> projector;
  if (!how.targets.empty())
    projector.emplace(mesh.triangles, fixed, how.targets);
  if (how.kink_radius != 0) {
    return MinimizeThroughConePoints(topology, energy_options, how.kink_radius,
                                     fixed, solver, rules, positions,
                                     projector ? &*projector : nullptr);
  }
  if (projector)
    return Minimize(energy, fixed, solver, rules, positions, &*projector);
  if (how.relax_rounds < 0)
    throw OptionsError("the relaxation rounds must be >= 0");
  // On the region the free vertices touch, when that is exact and smaller
  // (solve_region.h): a restoration costs what its region costs.
  return MinimizeRelaxingOnCollapse(mesh, energy, energy_options, fixed, solver,
                                    rules, how.relax_rounds, positions,
                                    /*redo_where_thinned=*/true);
}

}  // namespace willmore
