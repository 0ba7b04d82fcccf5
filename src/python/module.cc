// The Python module `willmore`: the calls of willmore.h on numpy arrays.
//
//   import willmore
//   V, F = willmore.read_mesh("bunny.obj")
//   V2, F2, report = willmore.fill(V, F)
//   willmore.write_mesh("bunny-filled.obj", V2, F2)
//
// V is an n x 3 float array, F an m x 3 integer array (0-based).  Each
// solve returns new arrays and a report dict with the keys of the command
// line's JSON report; invalid input raises ValueError with the command
// line's one-line message.  Solves run without the GIL and stop on Ctrl-C
// (KeyboardInterrupt).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/topology.h"
#include "willmore/willmore.h"

namespace py = pybind11;

namespace willmore {
namespace {

using RowMatrixXd =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixXi =
    Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::atomic<bool> interrupted{false};

extern "C" void OnInterrupt(int) { interrupted.store(true); }

// Runs `solve` without the GIL, with SIGINT setting the rules' interrupt
// flag instead of Python's; raises KeyboardInterrupt afterwards if it came.
template <typename Solve>
auto Interruptible(StoppingRules* rules, const Solve& solve) {
  interrupted.store(false);
  rules->interrupt = &interrupted;
  struct sigaction action = {}, previous = {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous);
  struct Restore {
    struct sigaction* previous;
    ~Restore() { sigaction(SIGINT, previous, nullptr); }
  } restore{&previous};
  decltype(solve()) result = [&] {
    py::gil_scoped_release release;
    return solve();
  }();
  if (interrupted.load()) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return result;
}

EnergyOptions EnergyOptionsFor(const std::string& boundary,
                               const std::vector<bool>& free_loops,
                               int num_threads) {
  EnergyOptions options;
  if (!ParseBoundaryMode(boundary, &options.boundary)) {
    throw OptionsError("boundary must be fixed or free, not '" + boundary +
                       "'");
  }
  options.free_loops = free_loops;
  options.num_threads = num_threads;
  return options;
}

// The free-vertex mask from a boolean (or 0/1) array of n entries.
VertexMask MaskFrom(const std::optional<Eigen::VectorXi>& free) {
  VertexMask mask;
  if (!free) return mask;
  mask.resize(free->size());
  for (Eigen::Index v = 0; v < free->size(); ++v) mask[v] = (*free)[v] != 0;
  return mask;
}

py::dict SummaryDict(const SolveSummary& summary) {
  py::dict report;
  report["termination"] = ToString(summary.termination);
  report["message"] = summary.message;
  report["initial_W"] = summary.initial_W;
  report["final_W"] = summary.final_W;
  report["iterations"] = static_cast<int>(summary.trace.size()) - 1;
  report["total_time"] = summary.total_time;
  if (!summary.stages.empty()) {
    py::list stages;
    for (const SolveStage& stage : summary.stages) {
      py::dict entry;
      entry["solver"] = stage.solver;
      entry["first_iteration"] = stage.first_iteration;
      stages.append(entry);
    }
    report["stages"] = stages;
  }
  if (summary.constraints) {
    const ConstraintReport& c = *summary.constraints;
    py::dict constraints;
    if (c.targets.area) constraints["target_area"] = *c.targets.area;
    if (c.targets.volume) constraints["target_volume"] = *c.targets.volume;
    constraints["area"] = c.area;
    constraints["volume"] = c.volume;
    constraints["reduced_volume"] = c.reduced_volume;
    constraints["relative_violation"] = c.relative_violation;
    constraints["pressure"] = c.multipliers.pressure;
    constraints["tension"] = c.multipliers.tension;
    constraints["stationarity"] = c.multipliers.stationarity;
    report["constraints"] = constraints;
  }
  py::list W, gradient;
  for (const IterationRecord& record : summary.trace) {
    W.append(record.W);
    gradient.append(record.gradient_norm);
  }
  report["trace_W"] = W;
  report["trace_gradient_norm"] = gradient;
  return report;
}

py::dict EnergyDict(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                    const EnergyOptions& options) {
  const TriangleMesh mesh = MeshFromMatrices(V, F);
  const MeshTopology topology = BuildTopology(mesh);
  const WillmoreEnergy energy(topology, options);
  const EnergyStatistics statistics = energy.Statistics(mesh.positions);
  const EdgeLengthSummary edges =
      SummarizeEdgeLengths(mesh.positions, mesh.triangles);
  py::dict report;
  report["vertices"] = mesh.num_vertices();
  report["faces"] = mesh.num_triangles();
  report["interior_edges"] = topology.num_interior_edges();
  report["boundary_edges"] = topology.num_boundary_edges();
  report["boundary_loops"] = topology.num_boundary_loops();
  report["boundary"] = BoundaryModeName(energy.boundary());
  report["W"] = statistics.W;
  report["W_bobenko"] = statistics.W / 2;
  report["min_beta"] = statistics.min_beta;
  report["cocircular_edges"] = statistics.cocircular_edges;
  report["shortest_edge"] = edges.shortest;
  report["median_edge"] = edges.median;
  return report;
}

StoppingRules RulesFor(int max_iterations, double max_time) {
  StoppingRules rules;
  rules.max_iterations = max_iterations;
  if (max_time > 0) rules.max_time_seconds = max_time;
  return rules;
}

}  // namespace
}  // namespace willmore

PYBIND11_MODULE(willmore, m) {
  using namespace willmore;
  m.doc() =
      "The discrete Willmore energy of Bobenko and Schroeder, Willmore flow, "
      "denoising, restoration and hole filling on numpy arrays.";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const OptionsError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def(
      "read_mesh",
      [](const std::string& path) {
        const TriangleMesh mesh = ReadMesh(path);
        return py::make_tuple(RowMatrixXd(mesh.positions.transpose()),
                              RowMatrixXi(mesh.triangles.transpose()));
      },
      py::arg("path"),
      "(V, F) of an OBJ, OFF, PLY or STL file, checked as the command line "
      "checks it.");
  m.def(
      "write_mesh",
      [](const std::string& path, const Eigen::MatrixXd& V,
         const Eigen::MatrixXi& F) { WriteMesh(path, MeshFromMatrices(V, F)); },
      py::arg("path"), py::arg("V"), py::arg("F"),
      "Writes OBJ, OFF or PLY by extension, atomically.");
  m.def(
      "energy",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
         const std::string& boundary, const std::vector<bool>& free_loops) {
        return EnergyDict(V, F, EnergyOptionsFor(boundary, free_loops, 1));
      },
      py::arg("V"), py::arg("F"), py::arg("boundary") = "fixed",
      py::arg("free_loops") = std::vector<bool>(),
      "The energy keys of `willmore energy`'s report as a dict: W, "
      "W_bobenko (= W / 2), min_beta, cocircular_edges, the counts and the "
      "edge lengths.");
  m.def(
      "gradient",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
         const std::string& boundary) {
        Eigen::MatrixXd G;
        Energy(V, F, &G, EnergyOptionsFor(boundary, {}, 1));
        return RowMatrixXd(G);
      },
      py::arg("V"), py::arg("F"), py::arg("boundary") = "fixed",
      "dW/dV, n x 3.");
  m.def(
      "minimize",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
         const std::string& solver, int max_iterations, double max_time,
         const std::optional<Eigen::VectorXi>& free,
         const std::string& boundary, int num_threads, bool keep_area,
         bool keep_volume, std::optional<double> area,
         std::optional<double> volume, std::optional<double> reduced_volume,
         double kink_radius, int relax_rounds, bool newton_hand_over,
         int lbfgs_rank, const std::string& symmetry, bool lbfgs_scaling) {
        MinimizeOptions options;
        options.solver.lbfgs_eigenvalue_scaling = lbfgs_scaling;
        if (symmetry != "" && symmetry != "revolution") {
          throw OptionsError("symmetry must be 'revolution' or '', not '" +
                             symmetry + "'");
        }
        options.revolution = symmetry == "revolution";
        options.relax_rounds = relax_rounds;
        options.solver.newton_hand_over = newton_hand_over;
        options.solver.lbfgs_rank = lbfgs_rank;
        options.constraints = {keep_area, keep_volume, area, volume,
                               reduced_volume};
        options.kink_radius = kink_radius;
        options.energy = EnergyOptionsFor(boundary, {}, num_threads);
        options.solver.num_threads = num_threads;
        options.automatic_solver = solver == "auto";
        if (!options.automatic_solver &&
            !ParseSolver(solver, &options.solver.solver)) {
          throw OptionsError("unknown solver '" + solver + "'");
        }
        options.rules = RulesFor(max_iterations, max_time);
        const VertexMask mask = MaskFrom(free);
        const Result result = Interruptible(
            &options.rules, [&] { return Minimize(V, F, options, mask); });
        return py::make_tuple(RowMatrixXd(result.V),
                              SummaryDict(result.summary));
      },
      py::arg("V"), py::arg("F"), py::arg("solver") = "auto",
      py::arg("max_iterations") = 200, py::arg("max_time") = 0.0,
      py::arg("free") = py::none(), py::arg("boundary") = "fixed",
      py::arg("num_threads") = 0, py::arg("keep_area") = false,
      py::arg("keep_volume") = false, py::arg("area") = py::none(),
      py::arg("volume") = py::none(), py::arg("reduced_volume") = py::none(),
      py::arg("kink_radius") = 0.0, py::arg("relax_rounds") = 100,
      py::arg("newton_hand_over") = true, py::arg("lbfgs_rank") = 0,
      py::arg("symmetry") = "", py::arg("lbfgs_scaling") = false,
      "A Willmore surface: W minimised over the free vertices (a boolean "
      "array; default: the boundary convention), optionally at fixed area "
      "and volume (keep_area, keep_volume, area, volume, reduced_volume; "
      "the report's 'constraints' gives the values, the pressure and the "
      "tension), and through cone points from kink_radius > 0 (radians; "
      "auto is then newton); where the collapse guard stops it, the mesh "
      "is relaxed tangentially and the solve goes on in rounds that keep "
      "every triangle above half the input's smallest angle, at most "
      "relax_rounds of them.  lm and dogleg hand over to newton where their "
      "progress "
      "turns linear on a closed mesh with nothing held (newton_hand_over; "
      "the report's 'stages' say where).  lbfgs_rank: the pairs LBFGS "
      "keeps (0: 20, and 10 for preconditioned-lbfgs from 20,000 free "
      "vertices); lbfgs_scaling: LBFGS from an inverse Hessian scaled to the "
      "last step's curvature (fewer iterations on spheres; it may thin "
      "triangles).  symmetry='revolution': among the surfaces of revolution "
      "about the vertical axis through the centroid, each ring of vertices "
      "moving as a whole (a closed mesh of revolution, solver 'auto', "
      "constraints held).  Returns (V, report).");
  m.def(
      "flow",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
         const std::string& integrator, double dt, int steps, bool adaptive_dt,
         const std::optional<Eigen::VectorXi>& free,
         const std::string& boundary, bool keep_area, bool keep_volume,
         std::optional<double> area, std::optional<double> volume,
         std::optional<double> reduced_volume, bool step_control,
         int relax_iterations) {
        FlowCallOptions options;
        options.flow.relax_iterations = relax_iterations;
        options.constraints = {keep_area, keep_volume, area, volume,
                               reduced_volume};
        options.energy = EnergyOptionsFor(boundary, {}, 0);
        if (!ParseIntegrator(integrator, &options.flow.integrator))
          throw OptionsError("unknown integrator '" + integrator + "'");
        options.flow.dt = dt;
        options.flow.adaptive_dt = adaptive_dt;
        options.flow.step_control = step_control;
        if (options.flow.integrator == Integrator::kBackwardEuler)
          options.flow.solver.solver = SolverKind::kLevenbergMarquardt;
        options.rules = RulesFor(steps, 0);
        const VertexMask mask = MaskFrom(free);
        const Result result = Interruptible(
            &options.rules, [&] { return Flow(V, F, options, mask); });
        return py::make_tuple(RowMatrixXd(result.V),
                              SummaryDict(result.summary));
      },
      py::arg("V"), py::arg("F"), py::arg("integrator") = "semi-implicit",
      py::arg("dt") = 1e-2, py::arg("steps") = 100,
      py::arg("adaptive_dt") = false, py::arg("free") = py::none(),
      py::arg("boundary") = "fixed", py::arg("keep_area") = false,
      py::arg("keep_volume") = false, py::arg("area") = py::none(),
      py::arg("volume") = py::none(), py::arg("reduced_volume") = py::none(),
      py::arg("step_control") = true, py::arg("relax_iterations") = 3,
      "Willmore flow for `steps` steps of dt, optionally at fixed area and "
      "volume (as minimize); with step_control (and a fixed dt) a step "
      "that does not lower W is retried at dt / 4, growing back to dt.  "
      "Once the smallest angle has fallen below half the input's, each "
      "step is followed by relax_iterations rounds of tangential "
      "relaxation (0: never).  Returns (V, report).");
  m.def(
      "denoise",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double scale,
         double noise, double tangential_stiffness, bool keep_volume,
         const std::optional<Eigen::VectorXi>& free, bool flip_edges,
         int relax_input) {
        DenoiseOptions options;
        options.flip_edges = flip_edges;
        options.input_relaxation_steps = relax_input;
        options.scale = scale;
        options.noise = noise;
        options.tangential_stiffness = tangential_stiffness;
        options.keep_volume = keep_volume;
        const VertexMask mask = MaskFrom(free);
        StoppingRules rules;
        const DenoiseResult result = Interruptible(&rules, [&] {
          return Denoise(V, F, options, mask, EnergyOptions(), rules);
        });
        py::dict report = SummaryDict(result.summary.solve);
        report["noise"] = result.summary.noise;
        report["moved"] = result.summary.moved;
        report["flow_time"] = result.summary.tau;
        report["median_edge"] = result.summary.median_edge;
        report["flipped_edges"] = result.summary.flipped_edges;
        report["relaxed_tangentially"] = result.summary.relaxed_tangentially;
        report["volume_before"] = result.summary.volume_before;
        report["volume_after"] = result.summary.volume_after;
        return py::make_tuple(RowMatrixXd(result.V), report);
      },
      py::arg("V"), py::arg("F"), py::arg("scale") = 0.0,
      py::arg("noise") = 0.0, py::arg("tangential_stiffness") = 10.0,
      py::arg("keep_volume") = true, py::arg("free") = py::none(),
      py::arg("flip_edges") = true, py::arg("relax_input") = 0,
      "Willmore denoising (scale 0: until the surface has moved as far as "
      "the noise, estimated unless given, both in median edge lengths), "
      "flowing on the triangles with the edges flipped that are plainly not "
      "Delaunay (flip_edges; F is kept), after relax_input steps of "
      "tangential relaxation of the input (for noise across the normals).  "
      "Returns (V, report).");
  m.def(
      "restore",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
         const Eigen::VectorXi& free, int rounds, int max_iterations,
         std::optional<double> scale, std::optional<std::string> start,
         std::optional<bool> choose, int patches, int relax) {
        RestorationOptions options;
        options.rounds = rounds;
        options.relaxation_steps = relax;
        if (scale) options.scale = *scale;
        if (start && !ParseLaplacianWeights(*start, &options.start_weights))
          throw OptionsError("start must be cotan or uniform, not '" + *start +
                             "'");
        if (choose && *choose && (scale || start))
          throw OptionsError(
              "choose picks the start and the scale; give it or start and "
              "scale, not both");
        options.choose_by_patches = choose ? *choose : !scale && !start;
        options.validation_patches = patches;
        options.max_iterations = max_iterations;
        StoppingRules rules;
        const VertexMask mask = MaskFrom(free);
        RestorationChoice choice;
        const Result result = Interruptible(&rules, [&] {
          return Restore(V, F, mask, options, EnergyOptions(), rules, &choice);
        });
        py::dict report = SummaryDict(result.summary);
        if (options.choose_by_patches) {
          py::list candidates;
          for (const RestorationCandidate& c : choice.candidates) {
            py::dict entry;
            entry["start"] = ToString(c.start_weights);
            entry["scale"] = c.scale;
            entry["patch_error"] = c.patch_error;
            candidates.append(entry);
          }
          report["candidates"] = candidates;
          report["chosen"] = choice.chosen;
          report["patches"] = choice.num_patches;
          report["depth"] = choice.depth;
        }
        return py::make_tuple(RowMatrixXd(result.V), report);
      },
      py::arg("V"), py::arg("F"), py::arg("free"), py::arg("rounds") = 3,
      py::arg("max_iterations") = 100, py::arg("scale") = py::none(),
      py::arg("start") = py::none(), py::arg("choose") = py::none(),
      py::arg("patches") = 4, py::arg("relax") = 30,
      "Restores the free vertices (a boolean array) with everything else "
      "held: from the region's bi-Laplacian fair (start: cotan or uniform), "
      "Willmore flow along the normals for the time (scale h)^2 (inf: W's "
      "minimum along them; 0: the fair alone).  By default (choose, unless "
      "scale or start is given) the start and the scale are those that "
      "rebuild `patches` known patches of the region's size nearby best; "
      "the report lists them with their mean distances (in median edge "
      "lengths) and the chosen index.  Where a triangle at a free vertex "
      "ends below half the damaged region's smallest angle, up to `relax` "
      "steps of tangential relaxation follow (0: none).  Returns (V, "
      "report).");
  m.def(
      "fill",
      [](const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
         const std::vector<int>& loops, bool refine, bool fair,
         double border_area, bool weld_pinches, bool choose, int relax_rounds,
         bool fall_back, double refine_density, double denser_density,
         double denser_margin) {
        if (relax_rounds < 0) throw OptionsError("relax_rounds must be >= 0");
        if (!(refine_density > 0) || !std::isfinite(refine_density))
          throw OptionsError("refine_density must be a number > 0");
        if (!(denser_density >= 0) || !std::isfinite(denser_density))
          throw OptionsError("denser_density must be a number >= 0");
        if (!(denser_margin > 0 && denser_margin <= 1))
          throw OptionsError("denser_margin must be in (0, 1]");
        FillOptions options;
        options.refinement.density = refine_density;
        options.denser_density = denser_density;
        options.denser_margin = denser_margin;
        options.relax_rounds = relax_rounds;
        options.fall_back_along_normals = fall_back;
        options.weld_pinches = weld_pinches;
        options.choose_by_patches = choose;
        options.refine = refine;
        options.fair = fair;
        const FillMatrixResult result = Interruptible(&options.rules, [&] {
          return Fill(V, F, options, loops, border_area);
        });
        py::dict report = SummaryDict(result.fairing);
        report["border_loop"] = result.border_loop;
        py::list holes;
        for (const HolePatch& patch : result.patches) {
          py::dict hole;
          hole["loop"] = patch.loop;
          hole["boundary_edges"] = patch.boundary_edges;
          hole["triangles"] = patch.num_triangles;
          hole["new_vertices"] = static_cast<int>(patch.new_vertices.size());
          hole["welded_vertices"] = static_cast<int>(patch.welded.size());
          holes.append(hole);
        }
        report["holes"] = holes;
        report["output_index"] = result.output_index;
        report["relaxed_tangentially"] = result.relaxed_tangentially;
        report["fell_back_along_normals"] = result.fell_back_along_normals;
        report["filled_by_fair"] = result.filled_by_fair;
        report["refined_denser"] = result.refined_denser;
        return py::make_tuple(RowMatrixXd(result.V), RowMatrixXi(result.F),
                              report);
      },
      py::arg("V"), py::arg("F"), py::arg("loops") = std::vector<int>(),
      py::arg("refine") = true, py::arg("fair") = true,
      py::arg("border_area") = 0.4, py::arg("weld_pinches") = true,
      py::arg("choose") = true, py::arg("relax_rounds") = 100,
      py::arg("fall_back") = true,
      py::arg("refine_density") = 1.4142135623730951,
      py::arg("denser_density") = FillOptions().denser_density,
      py::arg("denser_margin") = FillOptions().denser_margin,
      "Fills the holes (boundary loops; default every loop but an outer "
      "border) with G1 Willmore patches (choose: the cotan fair instead "
      "where it rebuilds known patches nearby closer, or fills known "
      "holes cut nearby closer; the report's "
      "filled_by_fair says so).  Where W thins a patch's triangle below "
      "half the start's smallest angle: at the collapse guard, relax_rounds "
      "rounds of relaxation; a converged patch relaxed tangentially "
      "(relaxed_tangentially); what is still thinner refaired along the "
      "normals (fall_back; fell_back_along_normals).  refine_density is "
      "Liepa's factor (fill --refine_density); the patches are refined at "
      "denser_density instead where known holes cut nearby come closer "
      "than denser_margin times as far (refined_denser; 0: no test; fill "
      "--denser_density).  Returns (V, F, "
      "report); the "
      "report's output_index gives each input row's row in V (with "
      "weld_pinches, the copies of a point a loop passes twice are welded "
      "into one vertex).");
}
