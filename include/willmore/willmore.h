// The library's entry point for callers who hold a mesh as matrices, as
// libigl does: V is n x 3 doubles (one vertex a row), F is m x 3 ints (one
// triangle a row, 0-based, counter-clockwise seen from outside).
//
//   #include <willmore/willmore.h>
//   Eigen::MatrixXd G;
//   const double W = willmore::Energy(V, F, &G);
//
// Each command of the command line has its call here, with the command's
// defaults in its options struct:
//
//   willmore::Result r = willmore::Minimize(V, F);     // r.V, r.summary
//   willmore::FillMatrixResult f = willmore::Fill(V, F);  // f.V, f.F
//
// Errors are willmore::Error (errors.h): InputError for a mesh that cannot
// be used, OptionsError for options that cannot, each with a one-line
// message as the command line prints it.  A solve that stops early (limit,
// interrupt through StoppingRules::interrupt) returns normally and says so
// in its summary's termination.
#ifndef WILLMORE_WILLMORE_H_
#define WILLMORE_WILLMORE_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/denoise.h"
#include "willmore/errors.h"
#include "willmore/fill_holes.h"
#include "willmore/flow.h"
#include "willmore/mesh.h"
#include "willmore/minimizer.h"
#include "willmore/restoration.h"
#include "willmore/solve_summary.h"
#include "willmore/surface_constraints.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// The mesh of V and F, checked like every file the library reads (finite
// coordinates, indices in range, manifold, consistently oriented).
TriangleMesh MeshFromMatrices(const Eigen::MatrixXd& V,
                              const Eigen::MatrixXi& F);

// The discrete Willmore energy W of (V, F) (Bobenko and Schroeder 2005;
// W_bobenko = W / 2), under `options`' boundary convention for open
// meshes.  With `gradient`, also dW/dV as an n x 3 matrix.
double Energy(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
              Eigen::MatrixXd* gradient = nullptr,
              const EnergyOptions& options = {});

// A selection of vertices, one entry per row of V: free[v] != 0 lets v
// move.  Empty: the boundary convention decides (a G1 boundary holds its
// loops and `fixed_rings` rings next to them; a closed mesh or a free
// boundary holds nothing).
using VertexMask = std::vector<char>;

// New positions, n x 3 in V's row order, and how the solve went.
struct Result {
  Eigen::MatrixXd V;
  SolveSummary summary;
};

struct MinimizeOptions {
  EnergyOptions energy;
  // The solver AutomaticSolver picks for the mesh (the command line's
  // --solver=auto); false: solver.solver.
  bool automatic_solver = true;
  SolverOptions solver;
  StoppingRules rules;
  int fixed_rings = 1;
  // Area and volume held or prescribed (surface_constraints.h); with any,
  // the automatic solver is preconditioned-lbfgs, and the summary's
  // `constraints` reports the values and the multipliers.
  ConstraintRequest constraints;
  // > 0: through cone points by continuation from this kink radius
  // (cone_point_continuation.h); the automatic solver is then newton, and
  // rules apply to each stage.
  double kink_radius = 0;
  // Without constraints or kink_radius: where the solve stops at the
  // collapse guard, relax the mesh tangentially and go on, at most this
  // many times (tangential_relaxation.h); 0 stops at the guard.
  int relax_rounds = 100;
  // Among the surfaces of revolution about the vertical axis through the
  // vertices' centroid (surface_of_revolution.h): for a closed mesh of
  // revolution with nothing held, the automatic solver only, and no
  // kink_radius; constraints are held.
  bool revolution = false;
};

// A Willmore surface: W minimised over the free vertices (over the region
// they touch alone where that is exact, solve_region.h).
Result Minimize(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                const MinimizeOptions& options = {},
                const VertexMask& free = {});

struct FlowCallOptions {
  EnergyOptions energy;
  FlowOptions flow;
  // rules.max_iterations is the number of steps.
  StoppingRules rules;
  int fixed_rings = 1;
  // Area and volume held or prescribed; every step keeps them.
  ConstraintRequest constraints;
};

// Willmore flow from (V, F) (flow.h), relaxing the mesh tangentially over
// F's triangles once they have degraded (options.flow.relax_iterations; 0:
// none), a mesh that cannot be oriented too.
Result Flow(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
            const FlowCallOptions& options = {}, const VertexMask& free = {});

struct DenoiseResult {
  Eigen::MatrixXd V;
  DenoiseSummary summary;
};

// Willmore denoising (denoise.h); with a selection, of the selected
// vertices over the region they touch.  rules.max_iterations is replaced by
// options.max_iterations (a limit per step).
DenoiseResult Denoise(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                      const DenoiseOptions& options = {},
                      const VertexMask& free = {},
                      const EnergyOptions& energy = {},
                      const StoppingRules& rules = {});

// Restoration of the selected vertices (restoration.h: the prior chosen on
// known patches nearby, or as options give it); `free` must select at
// least one vertex.  *choice (if given) reports the choice.
Result Restore(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
               const VertexMask& free, const RestorationOptions& options = {},
               const EnergyOptions& energy = {},
               const StoppingRules& rules = {},
               RestorationChoice* choice = nullptr);

struct FillMatrixResult {
  // The input's rows (less the copies welded at pinches, see
  // FillOptions::weld_pinches), then the new vertices.
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;  // the input's rows, then the patches
  // Each input row's row in V (a welded copy's is its kept vertex's).
  std::vector<int> output_index;
  std::vector<HolePatch> patches;
  SolveSummary fairing;
  int border_loop = -1;  // the outer border left open, or -1
  // The fairing over free positions thinned a triangle below half the
  // start's smallest angle, and its patches were relaxed tangentially or
  // faired along the normals instead (FillOptions::relax_rounds).
  bool relaxed_tangentially = false;
  bool fell_back_along_normals = false;
  // FillOptions::choose_by_patches filled by the cotan fair instead of W.
  bool filled_by_fair = false;
  // The patches were refined at FillOptions::denser_density.
  bool refined_denser = false;
};

// Fills `loops` (boundary loop indices as BuildTopology numbers them), or
// with `loops` empty every loop but an outer border (FindOuterBorder with
// border_area; 0 fills every loop).
FillMatrixResult Fill(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                      const FillOptions& options = {},
                      const std::vector<int>& loops = {},
                      double border_area = 0.4);

}  // namespace willmore

#endif  // WILLMORE_WILLMORE_H_
