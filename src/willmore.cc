#include "willmore/willmore.h"

#include <algorithm>
#include <optional>
#include <string>

#include "willmore/mesh_validation.h"
#include "willmore/solve_region.h"
#include "willmore/surface_minimization.h"
#include "willmore/surface_of_revolution.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"

namespace willmore {

TriangleMesh MeshFromMatrices(const Eigen::MatrixXd& V,
                              const Eigen::MatrixXi& F) {
  if (V.cols() != 3 || F.cols() != 3) {
    throw InputError(
        "(V, F): V must be n x 3 and F m x 3, not " + std::to_string(V.rows()) +
        " x " + std::to_string(V.cols()) + " and " + std::to_string(F.rows()) +
        " x " + std::to_string(F.cols()));
  }
  TriangleMesh mesh;
  mesh.positions = V.transpose();
  mesh.triangles = F.transpose();
  return CheckTriangleMesh(mesh, "(V, F)");
}

double Energy(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
              Eigen::MatrixXd* gradient, const EnergyOptions& options) {
  const TriangleMesh mesh = MeshFromMatrices(V, F);
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  Eigen::Matrix3Xd g;
  const double W = energy.Evaluate(mesh.positions, gradient ? &g : nullptr);
  if (gradient) *gradient = g.transpose();
  return W;
}

namespace {

// The mesh and its topology, checked against the options' boundary loops.
struct CheckedMesh {
  TriangleMesh mesh;
  MeshTopology topology;
};

CheckedMesh Check(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                  const EnergyOptions& energy) {
  CheckedMesh checked{MeshFromMatrices(V, F), {}};
  checked.topology = BuildTopology(checked.mesh);
  if (static_cast<int>(energy.free_loops.size()) >
      checked.topology.num_boundary_loops()) {
    throw OptionsError("(V, F): free_loops names loop " +
                       std::to_string(energy.free_loops.size() - 1) +
                       ", but the mesh has " +
                       std::to_string(checked.topology.num_boundary_loops()) +
                       " boundary loops");
  }
  return checked;
}

// Refuses a mesh that cannot be oriented where `what` needs an orientation.
void RequireOrientation(const CheckedMesh& checked, const std::string& what) {
  if (!checked.topology.consistently_oriented) {
    throw InputError("(V, F): " + what +
                     " needs an orientation (normals, an inside), and this "
                     "mesh cannot be oriented");
  }
}

void CheckRules(const StoppingRules& rules) {
  if (rules.max_iterations <= 0)
    throw OptionsError("the iteration limit must be > 0");
  if (!(rules.min_edge_ratio >= 0 && rules.min_edge_ratio < 1))
    throw OptionsError("the smallest edge ratio must be in [0, 1)");
  if (rules.progress_window < 0)
    throw OptionsError("the progress window must be >= 0");
}

// fixed[v] = !free[v], or the boundary convention's set where free is
// empty; refuses a mask of the wrong size and one that frees nothing.
std::vector<char> FixedFrom(const VertexMask& free, const CheckedMesh& checked,
                            const EnergyOptions& energy, int fixed_rings) {
  const int n = checked.mesh.num_vertices();
  std::vector<char> fixed;
  if (free.empty()) {
    if (fixed_rings < 0) throw OptionsError("fixed_rings must be >= 0");
    fixed = FixedVerticesFor(checked.topology, energy, fixed_rings);
  } else {
    if (static_cast<int>(free.size()) != n) {
      throw OptionsError("(V, F): the selection has " +
                         std::to_string(free.size()) + " entries for " +
                         std::to_string(n) + " vertices");
    }
    fixed.resize(n);
    for (int v = 0; v < n; ++v) fixed[v] = !free[v];
  }
  if (std::count(fixed.begin(), fixed.end(), 0) == 0)
    throw OptionsError("(V, F): no vertex is free to move");
  return fixed;
}

// The targets of `request` on the checked mesh, refused as the command line
// refuses them.
SurfaceConstraints TargetsFor(const ConstraintRequest& request,
                              const TriangleMesh& mesh,
                              const EnergyOptions& energy) {
  if (request.empty()) return {};
  if (energy.boundary == BoundaryMode::kFree) {
    throw OptionsError(
        "area and volume constraints do not go with the free boundary (its "
        "vertices at infinity have no area or volume)");
  }
  return ConstraintsForMesh(request, mesh.positions, mesh.triangles, "(V, F)");
}

}  // namespace

Result Minimize(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                const MinimizeOptions& options, const VertexMask& free) {
  CheckRules(options.rules);
  if (options.solver.lbfgs_rank < 0)
    throw OptionsError("the LBFGS rank must be >= 0 (0: the default)");
  const CheckedMesh checked = Check(V, F, options.energy);
  const WillmoreEnergy energy(checked.topology, options.energy);
  const std::vector<char> fixed =
      FixedFrom(free, checked, options.energy, options.fixed_rings);
  const SurfaceConstraints targets =
      TargetsFor(options.constraints, checked.mesh, options.energy);
  if (options.revolution) {
    if (!options.automatic_solver || options.kink_radius > 0 ||
        std::count(fixed.begin(), fixed.end(), 1) > 0) {
      throw OptionsError(
          "among surfaces of revolution: no solver, kink radius or held "
          "vertices (it runs its own LBFGS rounds on a closed mesh)");
    }
    RevolutionRings rings;
    std::string why;
    if (!FindRevolutionRings(checked.mesh, 1e-9, &rings, &why))
      throw InputError("(V, F): not a mesh of revolution: " + why);
    Eigen::Matrix3Xd x = checked.mesh.positions;
    Result result;
    result.summary = MinimizeAmongSurfacesOfRevolution(
        energy, checked.mesh.triangles, rings, targets, RevolutionOptions{},
        options.rules, &x);
    result.V = x.transpose();
    return result;
  }
  SurfaceMinimization how;
  how.targets = targets;
  how.kink_radius = options.kink_radius;
  how.relax_rounds = options.relax_rounds;
  SolverOptions solver = options.solver;
  if (options.automatic_solver) {
    solver.solver =
        AutomaticSolverFor(how, energy, fixed, checked.mesh.positions);
  }
  Eigen::Matrix3Xd x = checked.mesh.positions;
  Result result;
  result.summary =
      MinimizeSurface(checked.mesh, checked.topology, energy, options.energy,
                      fixed, solver, options.rules, how, &x);
  result.V = x.transpose();
  return result;
}

Result Flow(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
            const FlowCallOptions& options, const VertexMask& free) {
  CheckRules(options.rules);
  if (!(options.flow.dt > 0)) throw OptionsError("the time step must be > 0");
  const CheckedMesh checked = Check(V, F, options.energy);
  const WillmoreEnergy energy(checked.topology, options.energy);
  const std::vector<char> fixed =
      FixedFrom(free, checked, options.energy, options.fixed_rings);
  const SurfaceConstraints targets =
      TargetsFor(options.constraints, checked.mesh, options.energy);
  FlowOptions flow = options.flow;
  std::optional<ConstraintProjector> projector;
  if (!targets.empty()) {
    projector.emplace(checked.mesh.triangles, fixed, targets);
    flow.constraints = &*projector;
  }
  // Tangential relaxation, once the triangles degrade, over F's triangles
  // (each vertex star oriented on its own: a mesh that cannot be oriented
  // relaxes too).
  if (flow.relax_triangles == nullptr)
    flow.relax_triangles = &checked.mesh.triangles;
  Eigen::Matrix3Xd x = checked.mesh.positions;
  Result result;
  result.summary = Flow(energy, fixed, flow, options.rules, &x);
  result.V = x.transpose();
  return result;
}

DenoiseResult Denoise(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                      const DenoiseOptions& options, const VertexMask& free,
                      const EnergyOptions& energy_options,
                      const StoppingRules& caller_rules) {
  std::string why;
  if (!ValidateDenoiseOptions(options, &why)) throw OptionsError(why);
  const CheckedMesh checked = Check(V, F, energy_options);
  RequireOrientation(checked, "denoising");
  const WillmoreEnergy energy(checked.topology, energy_options);
  const std::vector<char> fixed = FixedFrom(free, checked, energy_options, 1);
  // The iteration limit is the options' (per step); the rest is the
  // caller's (a time limit, an interrupt).
  StoppingRules rules = caller_rules;
  rules.max_iterations = options.max_iterations;
  Eigen::Matrix3Xd x = checked.mesh.positions;
  DenoiseResult result;
  result.summary = DenoiseOverFreeRegion(checked.mesh, energy, energy_options,
                                         fixed, options, rules, &x);
  result.V = x.transpose();
  return result;
}

Result Restore(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
               const VertexMask& free, const RestorationOptions& options,
               const EnergyOptions& energy_options, const StoppingRules& rules,
               RestorationChoice* choice) {
  std::string why;
  if (!ValidateRestorationOptions(options, &why)) throw OptionsError(why);
  CheckRules(rules);
  if (free.empty())
    throw OptionsError("(V, F): restore needs a selection of free vertices");
  const CheckedMesh checked = Check(V, F, energy_options);
  RequireOrientation(checked, "restoration along the normals");
  const WillmoreEnergy energy(checked.topology, energy_options);
  const std::vector<char> fixed = FixedFrom(free, checked, energy_options, 1);
  Eigen::Matrix3Xd x = checked.mesh.positions;
  Result result;
  result.summary = RestoreAlongNormals(checked.mesh, energy, energy_options,
                                       fixed, options, rules, &x, choice);
  result.V = x.transpose();
  return result;
}

FillMatrixResult Fill(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                      const FillOptions& options, const std::vector<int>& loops,
                      double border_area) {
  CheckRules(options.rules);
  if (!(border_area >= 0 && border_area <= 1))
    throw OptionsError("the border area fraction must be in [0, 1]");
  const CheckedMesh checked = Check(V, F, options.energy);
  RequireOrientation(checked, "filling");
  const int num_loops = checked.topology.num_boundary_loops();
  if (num_loops == 0) throw InputError("(V, F): the mesh has no hole to fill");
  FillMatrixResult result;
  std::vector<int> chosen = loops;
  if (chosen.empty()) {
    if (border_area > 0) {
      result.border_loop =
          FindOuterBorder(checked.mesh, checked.topology, border_area);
    }
    for (int loop = 0; loop < num_loops; ++loop) {
      if (loop != result.border_loop) chosen.push_back(loop);
    }
    if (chosen.empty())
      throw InputError("(V, F): the only boundary loop is the outer border");
  }
  for (int loop : chosen) {
    if (loop < 0 || loop >= num_loops) {
      throw OptionsError("(V, F): there is no boundary loop " +
                         std::to_string(loop) + " (the mesh has " +
                         std::to_string(num_loops) + ")");
    }
  }
  FillResult filled;
  try {
    filled = FillHoles(checked.mesh, checked.topology, chosen, options);
  } catch (const Error&) {
    throw;
  } catch (const std::runtime_error& error) {
    throw InputError(std::string("(V, F): ") + error.what());
  }
  result.V = filled.mesh.positions.transpose();
  result.F = filled.mesh.triangles.transpose();
  result.patches = std::move(filled.patches);
  result.output_index = std::move(filled.output_index);
  result.relaxed_tangentially = filled.relaxed_tangentially;
  result.fell_back_along_normals = filled.fell_back_along_normals;
  result.filled_by_fair = filled.filled_by_fair;
  result.refined_denser = filled.refined_denser;
  result.fairing = std::move(filled.fairing);
  return result;
}

}  // namespace willmore
