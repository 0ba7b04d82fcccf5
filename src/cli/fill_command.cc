// willmore fill: close holes with Willmore patches, G1 to their
// surroundings.
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "command_registry.h"
#include "common_flags.h"
#include "solve_flags.h"
#include "willmore/fill_holes.h"
#include "willmore/mesh_validation.h"
#include "willmore/minimizer.h"
#include "willmore/topology.h"
#include "willmore/vertex_selection.h"

WILLMORE_FLAG(int32, max_hole_edges, 0, kFillCommand,
              "Only holes with at most this many boundary edges "
              "(0: no limit).");
WILLMORE_FLAG(string, holes, "all", kFillCommand,
              "'all', or a comma-separated list of boundary loop "
              "numbers (0-based, as the log lists them).");
WILLMORE_FLAG(double, border_area, 0.4, kFillCommand,
              "With --holes=all, leave open the longest loop when it "
              "holds most boundary edges and spans at least this fraction "
              "of the surface's area (the outer border of a scan); 0 fills "
              "every loop.");
WILLMORE_FLAG(bool, refine, true, kFillCommand,
              "Refine each patch to the edge density around its hole "
              "(Liepa 2003).");
WILLMORE_FLAG(double, refine_density, 1.4142135623730951, kFillCommand,
              "Liepa's density factor alpha: a patch triangle is split while "
              "alpha |centroid - corner| exceeds the local edge length.  "
              "The default sqrt 2 is Liepa's and CGAL's; sqrt 3 splits an "
              "equilateral triangle while its edge exceeds the local one, "
              "a patch as dense as the surface around it: closer on smooth "
              "surfaces (a sphere cap 1.06e-4 -> 7.1e-5 of the diagonal), "
              "farther on scans (docs/restoration.md).");
WILLMORE_FLAG(double, denser_density, willmore::FillOptions().denser_density,
              kFillCommand,
              "Once W or the fair is chosen, four known holes cut nearby "
              "are filled at --refine_density and at this denser factor, "
              "and the holes are refined at the denser one where its fills "
              "come closer than --denser_margin times the other's (the "
              "default sqrt 3: every cut torus 18-38% closer, the sphere "
              "cap 1.06e-4 -> 7.1e-5 of the diagonal; docs/restoration.md). "
              "Where the first test chose the fair, only for patches of at "
              "most 64 new vertices (FillOptions::denser_fair_patch_size, a "
              "cost bound).  0: no test.");
WILLMORE_FLAG(double, denser_margin, willmore::FillOptions().denser_margin,
              kFillCommand,
              "With --denser_density: the fraction of the known holes' "
              "distance at --refine_density that the denser fills must "
              "come under, in (0, 1].");
WILLMORE_FLAG(int32, progress_window,
              willmore::FillOptions().rules.progress_window, kFillCommand,
              "The fairing ends (CONVERGENCE) when this many iterations "
              "lowered W by less than --progress_tolerance of its decrease so "
              "far; 0 runs to the iteration limit.");
WILLMORE_FLAG(double, progress_tolerance,
              willmore::FillOptions().rules.progress_tolerance, kFillCommand,
              "See --progress_window.");
WILLMORE_FLAG(bool, fair_along_normals, false, kFillCommand,
              "Fair by minimising W along the normals from the "
              "bi-Laplace start (converges, no degenerate triangle) instead of "
              "over free positions with --solver (closer where the truth is "
              "known).");
WILLMORE_FLAG(bool, weld_pinches, true, kFillCommand,
              "Where a hole's loop passes twice through one point (a hole "
              "cut through a vertex leaves two copies of it), weld the copies "
              "into one vertex and fill the loop as the parts it bounds; the "
              "output has one vertex fewer per weld (each hole's "
              "welded_vertices in the report).  Otherwise no triangle may "
              "join the copies and the patch folds over the pinch.");
WILLMORE_FLAG(bool, fair_fallback, true, kFillCommand,
              "When the fairing over free positions still leaves a triangle "
              "at a new vertex below half the start's smallest angle after "
              "--relax_rounds (or stops at the collapse guard with "
              "--relax_rounds=0), fair the patches again from the bi-Laplace "
              "start along the normals, where no triangle degenerates (said "
              "on stderr and as fell_back_along_normals in the report).");
WILLMORE_FLAG(bool, fill_choice, true, kFillCommand,
              "Before fairing, restore two known patches of the new "
              "vertices' size nearby with the Willmore patch and with the "
              "cotan bi-Laplacian fair (as restore's --restore_choice); "
              "where W rebuilds them closer, also cut four known holes "
              "nearby and fill them as the holes are, by W and by the fair. "
              "W is kept only where it wins both; elsewhere the holes are "
              "filled by the fair (said on stderr and as filled_by_fair in "
              "the report). On holes cut into shared meshes as close or "
              "closer in every case, and closer than CGAL's fair in 14 of "
              "24 against 5.");
WILLMORE_FLAG(bool, fair, true, kFillCommand,
              "Willmore-fair the patches (otherwise only the bi-Laplace "
              "start is written).");

namespace willmore {
namespace cli {
namespace {

// `border` (or -1) is left out of 'all'; named in a list, it is filled.
std::vector<int> ChooseHoles(const MeshTopology& topology, int border) {
  const int num_loops = topology.num_boundary_loops();
  std::vector<int> candidates;
  if (FLAGS_holes == "all") {
    for (int loop = 0; loop < num_loops; ++loop) {
      if (loop != border) candidates.push_back(loop);
    }
  } else {
    std::stringstream stream(FLAGS_holes);
    std::string item;
    while (std::getline(stream, item, ',')) {
      size_t used = 0;
      int loop = -1;
      try {
        loop = std::stoi(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != item.size() || loop < 0) {
        throw UsageError(
            "--holes must be 'all' or loop numbers like 0,3,4, "
            "not '" +
            FLAGS_holes + "'");
      }
      if (loop >= num_loops) {
        throw UsageError("--holes: " + FLAGS_input + " has " +
                         std::to_string(num_loops) +
                         " boundary loops (0-based), not " + item);
      }
      candidates.push_back(loop);
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()),
                     candidates.end());
  }
  std::vector<int> chosen;
  for (int loop : candidates) {
    const int edges = static_cast<int>(topology.boundary_loops[loop].size());
    if (FLAGS_max_hole_edges > 0 && edges > FLAGS_max_hole_edges) continue;
    chosen.push_back(loop);
  }
  return chosen;
}

}  // namespace

int RunFillCommand() {
  if (FLAGS_max_hole_edges < 0)
    throw UsageError("--max_hole_edges must be >= 0");
  if (FLAGS_progress_window < 0)
    throw UsageError("--progress_window must be >= 0");
  if (!(FLAGS_progress_tolerance > 0))
    throw UsageError("--progress_tolerance must be > 0");
  if (!(FLAGS_border_area >= 0 && FLAGS_border_area <= 1))
    throw UsageError("--border_area must be in [0, 1]");
  if (!(FLAGS_refine_density > 0) || !std::isfinite(FLAGS_refine_density))
    throw UsageError("--refine_density must be a number > 0");
  if (!(FLAGS_denser_density >= 0) || !std::isfinite(FLAGS_denser_density))
    throw UsageError("--denser_density must be a number >= 0 (0: no test)");
  if (!(FLAGS_denser_margin > 0 && FLAGS_denser_margin <= 1))
    throw UsageError("--denser_margin must be in (0, 1]");
  const bool automatic = FLAGS_solver.empty() || FLAGS_solver == "auto";
  SolverOptions solver =
      SolverOptionsFromFlags(automatic ? "semi-implicit" : FLAGS_solver);
  if (!(FLAGS_relative_dt > 0)) throw UsageError("--relative_dt must be > 0");
  if (FLAGS_relax_rounds < 0) throw UsageError("--relax_rounds must be >= 0");
  solver.relative_initial_dt = FLAGS_relative_dt;
  StoppingRules rules = StoppingRulesFromFlags(FLAGS_max_iterations);
  rules.progress_window = FLAGS_progress_window;
  rules.progress_tolerance = FLAGS_progress_tolerance;
  CheckOutputFlags();
  MeshRepairReport repair;
  const TriangleMesh input = LoadInputMesh(&repair);
  const MeshTopology input_topology = BuildTopology(input);
  RequireOrientation(input_topology,
                     "fill (its patches take the surface's orientation)");
  EnergyOptions energy_options = EnergyOptionsFromFlags();
  energy_options.num_threads = FLAGS_num_threads;
  CheckFreeLoops(energy_options, input_topology.num_boundary_loops());
  const WillmoreEnergy input_energy(input_topology, energy_options);
  // An open scan's outer border is not a hole: filling it would close the
  // scan behind itself (a 1285-edge border gave a 13k-vertex patch).
  double spanned = 0;
  const int border =
      FLAGS_holes == "all" && FLAGS_border_area > 0
          ? FindOuterBorder(input, input_topology, FLAGS_border_area, &spanned)
          : -1;
  const std::vector<int> holes = ChooseHoles(input_topology, border);
  if (holes.empty()) {
    throw UsageError(FLAGS_input + ": no hole to fill (" +
                     std::to_string(input_topology.num_boundary_loops()) +
                     " boundary loops" +
                     (border >= 0 ? ", loop " + std::to_string(border) +
                                        " taken as the outer border"
                                  : std::string()) +
                     "; see --holes and --max_hole_edges)");
  }
  if (border >= 0) {
    LOG(WARNING) << FLAGS_input << ": loop " << border << " ("
                 << input_topology.boundary_loops[border].size()
                 << " edges, spanning " << spanned
                 << " of the surface's area) is taken as the outer border "
                    "and left open; --holes="
                 << border << " fills it";
  }
  if (automatic) {
    // Measured on the shark and the elephant (docs/solvers.md): preconditioned
    // LBFGS is the fastest and, against the semi-implicit flow, the lowest.
    solver.solver = SolverKind::kPreconditionedLbfgs;
    LOG(INFO) << "--solver=auto chose " << SolverName(solver.solver);
  }
  InstallInterruptHandlers();
  FillOptions options;
  options.refine = FLAGS_refine;
  options.refinement.density = FLAGS_refine_density;
  options.denser_density = FLAGS_denser_density;
  options.denser_margin = FLAGS_denser_margin;
  options.fair = FLAGS_fair;
  options.along_normals = FLAGS_fair_along_normals;
  options.weld_pinches = FLAGS_weld_pinches;
  options.fall_back_along_normals = FLAGS_fair_fallback;
  options.relax_rounds = FLAGS_relax_rounds;
  options.choose_by_patches = FLAGS_fill_choice;
  options.energy = energy_options;
  options.solver = solver;
  options.rules = rules;
  FillResult filled;
  try {
    filled = FillHoles(input, input_topology, holes, options);
  } catch (const std::runtime_error& error) {
    throw InputError(FLAGS_input + ": " + error.what());
  }
  // A last check that the filled mesh is a valid manifold mesh, through the
  // same validation as every input.
  try {
    CheckTriangleMesh(filled.mesh, FLAGS_output);
  } catch (const InputError& error) {
    throw InputError(FLAGS_input + ": the filled mesh is not valid (" +
                     error.what() + ")");
  }
  const std::vector<HolePatch>& patches = filled.patches;
  // One line in all; each hole's with -v=1 (and always in the report).
  size_t num_triangles = 0, num_new_vertices = 0, num_welded = 0;
  for (const HolePatch& patch : patches) {
    num_triangles += patch.num_triangles;
    num_new_vertices += patch.new_vertices.size();
    num_welded += patch.welded.size();
  }
  if (num_welded > 0) {
    LOG(INFO) << "welded " << num_welded << " vertex cop"
              << (num_welded == 1 ? "y" : "ies")
              << " that a hole's loop met twice at one point (a hole cut "
                 "through a vertex; --noweld_pinches keeps them)";
  }
  LOG(INFO) << "filled " << patches.size() << " hole"
            << (patches.size() == 1 ? "" : "s") << " with " << num_triangles
            << " triangles and " << num_new_vertices
            << " new vertices (each hole's in the report, and with -v=1)";
  for (const HolePatch& patch : patches) {
    const int first = input_topology.boundary_loops[patch.loop][0];
    VLOG(1) << "hole " << patch.loop << ": " << patch.boundary_edges
            << " edges (from vertex "
            << (input.file_vertex.empty() ? first : input.file_vertex[first])
            << "), " << patch.num_triangles << " triangles, "
            << patch.new_vertices.size() << " new vertices";
  }
  const TriangleMesh& result = filled.mesh;
  const MeshTopology topology = BuildTopology(result);
  const WillmoreEnergy energy(topology, energy_options);
  const SolveSummary& summary = filled.fairing;
  const double triangulation_time = filled.triangulation_seconds;
  const bool fell_back = filled.fell_back_along_normals;
  if (filled.relaxed_tangentially) {
    LOG(INFO) << "the fairing over free positions thinned a triangle below "
                 "half the start's smallest angle; its patches were relaxed "
                 "tangentially (--relax_rounds=0 keeps them as faired)";
  }
  if (fell_back) {
    LOG(INFO) << "the fairing over free positions degenerated a triangle "
                 "(below half the start's smallest angle, or at the collapse "
                 "guard); faired along the normals instead (--nofair_fallback "
                 "keeps the fairing over free positions)";
  }
  if (filled.choice.chosen >= 0) {
    std::ostringstream cut_holes;
    if (filled.cut_hole_choice.num_patches > 0) {
      cut_holes.precision(3);
      cut_holes << "; on " << filled.cut_hole_choice.num_patches
                << " known holes cut nearby: W "
                << filled.cut_hole_choice.candidates[0].patch_error
                << ", the cotan fair "
                << filled.cut_hole_choice.candidates[1].patch_error;
    }
    LOG(INFO) << "--fill_choice: "
              << (filled.filled_by_fair ? "filled by the cotan fair" : "kept W")
              << "; on " << filled.choice.num_patches
              << " known patches (mean distance, h: "
              << DescribePatchErrors(filled.choice) << ")" << cut_holes.str();
  }
  if (filled.density_choice.num_patches > 0) {
    LOG(INFO) << "--denser_density: on " << filled.density_choice.num_patches
              << " known holes cut nearby, filled at --refine_density="
              << FLAGS_refine_density << " " << std::setprecision(3)
              << filled.density_choice.candidates[0].patch_error << " h, at "
              << FLAGS_denser_density << " "
              << filled.density_choice.candidates[1].patch_error << " h; "
              << (filled.refined_denser ? "refined at the denser"
                                        : "kept --refine_density");
  }
  WriteResults(
      *FindCommand("fill"), input, input_topology, input_energy, result,
      topology, energy, summary, [&](JsonWriter* json) {
        json->Key("triangulation_time").Number(triangulation_time);
        json->Key("relaxed_tangentially").Bool(filled.relaxed_tangentially);
        json->Key("fell_back_along_normals").Bool(fell_back);
        json->Key("filled_by_fair").Bool(filled.filled_by_fair);
        json->Key("refined_denser").Bool(filled.refined_denser);
        json->Key("border_loop");
        if (border >= 0) {
          json->Integer(border);
        } else {
          json->Null();
        }
        json->Key("holes").BeginArray();
        for (const HolePatch& patch : patches) {
          json->BeginObject();
          json->Key("loop").Integer(patch.loop);
          json->Key("boundary_edges").Integer(patch.boundary_edges);
          json->Key("triangles").Integer(patch.num_triangles);
          json->Key("new_vertices")
              .Integer(static_cast<long long>(patch.new_vertices.size()));
          json->Key("largest_dihedral_of_triangulation")
              .Number(patch.largest_dihedral);
          // G1: the dihedral angles across the loop against those around.
          json->Key("largest_dihedral_jump")
              .Number(LargestDihedralJump(input_topology, patch.loop, result,
                                          topology, filled.output_index));
          json->Key("welded_vertices")
              .Integer(static_cast<long long>(patch.welded.size()));
          json->EndObject();
        }
        json->EndArray();
      });
  return PrintOutcome(FLAGS_output, result, topology, energy, summary);
}

}  // namespace cli
}  // namespace willmore
