// willmore minimize: a Willmore surface from a mesh, by any solver.
#include <glog/logging.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <sstream>

#include "command_registry.h"
#include "common_flags.h"
#include "constraint_flags.h"
#include "energy_report.h"
#include "json_writer.h"
#include "selection_flags.h"
#include "solve_flags.h"
#include "willmore/cone_point_continuation.h"
#include "willmore/errors.h"
#include "willmore/minimizer.h"
#include "willmore/restoration.h"
#include "willmore/surface_minimization.h"
#include "willmore/surface_of_revolution.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"
#include "willmore/vertex_selection.h"

WILLMORE_FLAG(bool, along_normals, true, kRestoreCommand,
              "From the bi-Laplacian fair of the region (--restore_start), "
              "Willmore flow for the time (--restore_scale h)^2 with each "
              "free vertex moving along its normal (the triangles stay "
              "sound); false minimises W over free positions with --solver "
              "(W sees circles, not lengths: vertices slide until an edge "
              "collapses).");
WILLMORE_FLAG(bool, restore_choice, true, kRestoreCommand,
              "With --along_normals: choose the start and the scale by "
              "restoring --restore_patches known patches of the region's "
              "size nearby with each of the Willmore patch, the flow from "
              "the cotan fair for (3 h)^2 and h^2, the cotan fair alone, the "
              "flow from the uniform fair for h^2 and the uniform fair alone, "
              "and taking the one that rebuilt them closest; "
              "false (implied by --restore_start or --restore_scale): "
              "--restore_start and --restore_scale as given.");
WILLMORE_FLAG(int32, restore_patches, 4, kRestoreCommand,
              "With --restore_choice: the number of known patches, spread "
              "over the nearest ring of vertices at least 2 depth + 3 rings "
              "from the region (depth: its rings from the held vertices to "
              "its deepest vertex).");
WILLMORE_FLAG(string, restore_start, "cotan", kRestoreCommand,
              "With --along_normals and no --restore_choice: the weights of "
              "the bi-Laplacian fair the region starts from, cotan (as "
              "CGAL's fair) or uniform.");
WILLMORE_FLAG(double, restore_scale, std::numeric_limits<double>::infinity(),
              kRestoreCommand,
              "With --along_normals and no --restore_choice: the flow's time "
              "is (S h)^2, h the median edge length; inf minimises W along "
              "the normals (the region's Willmore patch); 0 keeps the fair "
              "alone.");
WILLMORE_FLAG(int32, restore_rounds, 3, kRestoreCommand,
              "With --along_normals: the flow's steps, the normals "
              "recomputed between them.");
WILLMORE_FLAG(int32, restore_relax, 30, kRestoreCommand,
              "With --along_normals: where a triangle at a free vertex ends "
              "below half the damaged region's smallest angle (the fair "
              "places the vertices, the flow moves them along their "
              "normals, and neither evens triangles out), up to this many "
              "steps of tangential relaxation, to that floor; still below, "
              "the next candidate of --restore_choice that keeps it "
              "(relaxed alike) is taken.  0: neither.");

WILLMORE_FLAG(double, kink_radius, 0, kMinimizeCommand,
              "Radians, at most 0.5: minimise through cone points (cocircular "
              "diamonds, where gradient solvers and newton stall) by "
              "continuation: each diamond's beta smoothed within this radius "
              "(a polynomial in beta^2), the radius shrunk by sqrt(10) a "
              "stage down to 1e-4, then W itself; --max_iterations applies "
              "to each stage.  For newton (auto) and the gradient-problem "
              "solvers; 0: W itself from the start.");

WILLMORE_FLAG(string, symmetry, "", kMinimizeCommand,
              "revolution: minimise among the surfaces of revolution about "
              "the vertical axis through the vertices' centroid, each ring "
              "of vertices (one height, one distance from the axis) moving "
              "as a whole along the profile's normal, in rounds of 100 "
              "LBFGS iterations; for a closed mesh of revolution such as a "
              "torus on its grid of curvature lines, whose cone points stop "
              "every other solver (configs/clifford.flags).  Empty: none.");

namespace willmore {
namespace cli {

// --restore_choice, unless --restore_start or --restore_scale names the
// restoration.
bool RestorationChosenOnPatches() {
  if (WILLMORE_FLAG_GIVEN(restore_choice)) return FLAGS_restore_choice;
  return !WILLMORE_FLAG_GIVEN(restore_start) &&
         !WILLMORE_FLAG_GIVEN(restore_scale);
}

void ReportRestorationChoice(const RestorationChoice& choice) {
  if (!RestorationChosenOnPatches()) return;
  if (choice.chosen < 0) {
    LOG(WARNING) << "restore: no known patch of the region's size fits "
                    "around it; the Willmore patch from the cotan fair";
    return;
  }
  LOG(INFO) << "restore: chose " << Describe(choice.candidates[choice.chosen])
            << " on " << choice.num_patches << " known patches of depth "
            << choice.depth
            << " (mean distance, h: " << DescribePatchErrors(choice) << ")";
}

void WriteRestorationChoice(const RestorationChoice& choice, JsonWriter* json) {
  json->Key("restoration").BeginObject();
  json->Key("chosen_on_patches").Bool(RestorationChosenOnPatches());
  if (RestorationChosenOnPatches()) {
    json->Key("depth").Integer(choice.depth);
    json->Key("patches").Integer(choice.num_patches);
    json->Key("candidates").BeginArray();
    for (const RestorationCandidate& candidate : choice.candidates) {
      json->BeginObject();
      json->Key("start").String(ToString(candidate.start_weights));
      if (std::isinf(candidate.scale)) {
        json->Key("scale").String("inf");
      } else {
        json->Key("scale").Number(candidate.scale);
      }
      json->Key("patch_error").Number(candidate.patch_error);
      json->EndObject();
    }
    json->EndArray();
    json->Key("chosen").Integer(choice.chosen);
  }
  json->EndObject();
}

// Prints the result's energy keys and the termination as one JSON line.
int PrintOutcome(const std::string& output, const TriangleMesh& result,
                 const MeshTopology& topology, const WillmoreEnergy& energy,
                 const SolveSummary& summary) {
  JsonWriter json;
  json.BeginObject();
  WriteEnergyKeys(output, result, topology, energy, &json);
  json.Key("termination").String(ToString(summary.termination));
  json.Key("iterations")
      .Integer(static_cast<long long>(summary.trace.size()) - 1);
  json.Key("total_time").Number(summary.total_time);
  json.EndObject();
  std::cout << json.text() << std::endl;
  return summary.termination == Termination::kInterrupted ? 130 : 0;
}

// The pipeline of minimize and restore; `choose_fixed` says which vertices
// stay put (it runs after the mesh is read, before any work).
int RunMinimization(const std::string& command_name,
                    const std::function<std::vector<char>(
                        const TriangleMesh&, const MeshTopology&,
                        const EnergyOptions&)>& choose_fixed) {
  EnergyOptions energy_options = EnergyOptionsFromFlags();
  energy_options.num_threads = FLAGS_num_threads;
  if (FLAGS_relax_rounds < 0) throw UsageError("--relax_rounds must be >= 0");
  if (!(FLAGS_kink_radius >= 0 && FLAGS_kink_radius <= kMaxKinkRadius)) {
    throw UsageError("--kink_radius must lie in [0, 0.5] radians");
  }
  const bool automatic = FLAGS_solver.empty() || FLAGS_solver == "auto";
  SolverOptions solver =
      SolverOptionsFromFlags(automatic ? "semi-implicit" : FLAGS_solver);
  if (!(FLAGS_relative_dt > 0)) throw UsageError("--relative_dt must be > 0");
  solver.relative_initial_dt = FLAGS_relative_dt;
  if (FLAGS_kink_radius > 0 && !automatic &&
      !SolverTakesKinkSmoothing(solver.solver)) {
    throw UsageError(
        "--kink_radius takes newton, gradient-lbfgs, "
        "gradient-ncg, preconditioned-lbfgs or "
        "preconditioned-ncg, not --solver=" +
        FLAGS_solver);
  }
  const StoppingRules rules = StoppingRulesFromFlags(FLAGS_max_iterations);
  CheckOutputFlags();
  MeshRepairReport repair;
  const TriangleMesh input = LoadInputMesh(&repair);
  const MeshTopology topology = BuildTopology(input);
  if (command_name == "restore" && FLAGS_along_normals)
    RequireOrientation(topology,
                       "restore --along_normals (the default; "
                       "--along_normals=false needs none)");
  CheckFreeLoops(energy_options, topology.num_boundary_loops());
  const WillmoreEnergy energy(topology, energy_options);
  const std::vector<char> fixed = choose_fixed(input, topology, energy_options);
  if (std::count(fixed.begin(), fixed.end(), 0) == 0) {
    throw UsageError(FLAGS_input + ": no vertex is free to move");
  }
  // Before any work, and naming the file.
  if (command_name == "restore" && FLAGS_along_normals) {
    try {
      CheckRestorationSelection(input.triangles, fixed);
    } catch (const OptionsError& error) {
      throw UsageError(FLAGS_input + ": " + error.what());
    }
  }
  // Area and volume constraints (minimize only): the gradient-problem
  // solvers and the semi-implicit flow hold them; auto picks
  // preconditioned-lbfgs.
  const SurfaceConstraints targets =
      command_name == "minimize" ? ConstraintsFromFlags(input, energy_options)
                                 : SurfaceConstraints{};
  if (!targets.empty() && !automatic &&
      !SolverTakesConstraints(solver.solver)) {
    throw UsageError(
        "--solver=" + FLAGS_solver +
        " does not hold area or volume constraints (a constraint "
        "couples every vertex, and the normal equations would be "
        "dense); use auto, semi-implicit, gradient-lbfgs, "
        "gradient-ncg, preconditioned-lbfgs, preconditioned-ncg or newton");
  }
  // Among the surfaces of revolution: a problem of its own, refused with
  // what it does not hold.
  RevolutionRings rings;
  const bool revolution = !FLAGS_symmetry.empty();
  if (revolution) {
    if (FLAGS_symmetry != "revolution") {
      throw UsageError("--symmetry must be revolution or empty, not '" +
                       FLAGS_symmetry + "'");
    }
    if (!automatic || FLAGS_kink_radius > 0 ||
        std::count(fixed.begin(), fixed.end(), 1) > 0) {
      throw UsageError(
          "--symmetry=revolution takes no --solver, --kink_radius or held "
          "vertices (it runs its own LBFGS rounds on a closed mesh)");
    }
    std::string why;
    if (!FindRevolutionRings(input, 1e-9, &rings, &why)) {
      throw InputError(FLAGS_input +
                       ": not a mesh of revolution about the "
                       "vertical axis through its centroid: " +
                       why);
    }
  }
  SurfaceMinimization how;
  how.targets = targets;
  how.kink_radius = FLAGS_kink_radius;
  how.relax_rounds = FLAGS_relax_rounds;
  const bool along_normals = command_name == "restore" && FLAGS_along_normals;
  if (automatic && !along_normals && !revolution) {
    solver.solver = AutomaticSolverFor(how, energy, fixed, input.positions);
    LOG(INFO) << "--solver=auto chose " << SolverName(solver.solver);
  }
  InstallInterruptHandlers();
  TriangleMesh result = input;
  SolveSummary summary;
  RestorationChoice choice;
  if (along_normals) {
    RestorationOptions restoration;
    restoration.rounds = FLAGS_restore_rounds;
    restoration.scale = FLAGS_restore_scale;
    ParseLaplacianWeights(FLAGS_restore_start, &restoration.start_weights);
    restoration.choose_by_patches = RestorationChosenOnPatches();
    restoration.validation_patches = FLAGS_restore_patches;
    restoration.relaxation_steps = FLAGS_restore_relax;
    if (WILLMORE_FLAG_GIVEN(max_iterations))
      restoration.max_iterations = FLAGS_max_iterations;
    summary =
        RestoreAlongNormals(input, energy, energy_options, fixed, restoration,
                            rules, &result.positions, &choice);
    ReportRestorationChoice(choice);
  } else if (revolution) {
    summary = MinimizeAmongSurfacesOfRevolution(energy, input.triangles, rings,
                                                targets, RevolutionOptions{},
                                                rules, &result.positions);
  } else {
    summary = MinimizeSurface(input, topology, energy, energy_options, fixed,
                              solver, rules, how, &result.positions);
  }
  WriteResults(*FindCommand(command_name), input, topology, energy, result,
               topology, energy, summary, [&](JsonWriter* json) {
                 if (along_normals) WriteRestorationChoice(choice, json);
               });
  return PrintOutcome(FLAGS_output, result, topology, energy, summary);
}

int RunMinimizeCommand() {
  return RunMinimization(
      "minimize", [](const TriangleMesh&, const MeshTopology& topology,
                     const EnergyOptions& options) {
        return FixedVerticesFor(topology, options, FLAGS_fixed_rings);
      });
}

int RunRestoreCommand() {
  if (NumSelectionFlagsGiven() != 1) {
    throw UsageError(
        "restore needs exactly one of --free_vertices, --free_faces, "
        "--free_sphere and --free_property");
  }
  CheckSelectionFlags();
  if (FLAGS_restore_rounds <= 0)
    throw UsageError("--restore_rounds must be > 0");
  if (!(FLAGS_restore_scale >= 0)) {
    throw UsageError(
        "--restore_scale must be >= 0 (0: the fair alone; inf: the Willmore "
        "patch)");
  }
  if (FLAGS_restore_patches <= 0)
    throw UsageError("--restore_patches must be > 0");
  if (FLAGS_restore_relax < 0)
    throw UsageError("--restore_relax must be >= 0 (0: no relaxation)");
  if (WILLMORE_FLAG_GIVEN(restore_choice) && FLAGS_restore_choice &&
      (WILLMORE_FLAG_GIVEN(restore_start) ||
       WILLMORE_FLAG_GIVEN(restore_scale))) {
    throw UsageError(
        "--restore_choice chooses the start and the scale; give it or "
        "--restore_start and --restore_scale, not both");
  }
  LaplacianWeights start_weights;
  if (!ParseLaplacianWeights(FLAGS_restore_start, &start_weights)) {
    throw UsageError("--restore_start must be cotan or uniform, not '" +
                     FLAGS_restore_start + "'");
  }
  if (FLAGS_along_normals && !FLAGS_solver.empty() && FLAGS_solver != "auto") {
    throw UsageError("--solver=" + FLAGS_solver +
                     " applies to restore with --along_normals=false");
  }
  return RunMinimization("restore", FixedVerticesFromFlags);
}

}  // namespace cli
}  // namespace willmore
