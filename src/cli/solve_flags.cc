#include "solve_flags.h"

#include <glog/logging.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <vector>

#include "command_registry.h"
#include "common_flags.h"
#include "constraint_flags.h"
#include "energy_report.h"
#include "json_writer.h"
#include "progress_display.h"
#include "python_plots.h"
#include "willmore/atomic_file.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"

WILLMORE_PATH_FLAG(output, "", kWritingCommands,
                   "Output mesh (.obj, .off or .ply).");
WILLMORE_FLAG(string, solver, "", kSolvingCommands,
              "lm, dogleg, lbfgs, bfgs, ncg, steepest, gradient-lbfgs, "
              "gradient-ncg, preconditioned-lbfgs, preconditioned-ncg, "
              "semi-implicit or newton (trust-region Newton on the exact "
              "Hessian); minimize, restore and fill also take 'auto' (the "
              "default): preconditioned-lbfgs for closed meshes without "
              "cocircular diamonds and for fill, dogleg otherwise.  flow "
              "--integrator=backward-euler defaults to lm.");
WILLMORE_FLAG(string, residual, "chord", kSolvingCommands,
              "Residual form of the Ceres problem: 'chord' (Q + 1 with the "
              "angle loss, smooth at beta = 0), 'scalar' (sqrt(2 beta)), or "
              "'gradient' (grad W with Jacobian K: Gauss-Newton on the "
              "gradient equations, for lm and dogleg in minimize).");
WILLMORE_FLAG(int32, lbfgs_rank, 0, kSolvingCommands | kCompareCommand,
              "Pairs of vectors LBFGS keeps (lbfgs, gradient-lbfgs, "
              "preconditioned-lbfgs), 48 bytes a vertex each; 0: 20, and 10 "
              "for preconditioned-lbfgs from 20,000 free vertices, where "
              "they cost memory and time.");
WILLMORE_FLAG(bool, lbfgs_scaling, false, kSolvingCommands | kCompareCommand,
              "LBFGS (lbfgs, gradient-lbfgs, preconditioned-lbfgs) starts "
              "each iteration from an inverse Hessian scaled to the last "
              "step's curvature instead of the identity: 2-24 times fewer "
              "iterations to W's minimum on spheres.  It thins some "
              "meshes' triangles without an edge collapsing (the elephant "
              "to 0.99 degrees in its first solve), which minimize then "
              "redoes in rounds at the angle floor (--relax_rounds).");
WILLMORE_FLAG(bool, newton_hand_over, true, kSolvingCommands | kCompareCommand,
              "lm and dogleg on the chord residual, on a closed mesh with "
              "nothing held: hand over to newton where the trust region's "
              "progress turns linear, and back if newton stalls on a cone "
              "point; the report's stages say where.  false: the trust "
              "region alone.");
WILLMORE_FLAG(string, linear_solver, "cholesky",
              kSolvingCommands | kCompareCommand,
              "Trust-region linear solver: 'cholesky' (SPARSE_NORMAL_CHOLESKY) "
              "or 'cgnr'.");
WILLMORE_FLAG(string, sparse_backend, "suitesparse",
              kSolvingCommands | kCompareCommand,
              "Sparse library for 'cholesky': 'suitesparse' or 'eigen'.");
WILLMORE_FLAG(string, semi_implicit_solver, "ldlt",
              kSolvingCommands | kCompareCommand,
              "Linear solver of the semi-implicit step: 'ldlt' (K is "
              "symmetric), 'lu' or 'bicgstab'.");
WILLMORE_FLAG(int32, max_iterations, 200,
              kSelectingCommands | kMinimizeCommand | kFillCommand,
              "Iteration limit.");
WILLMORE_FLAG(
    int32, relax_rounds, 100, kMinimizeCommand | kRestoreCommand | kFillCommand,
    "Over free positions: where the solve stops at the collapse "
    "guard (EDGE_COLLAPSE), relax the mesh tangentially (each free "
    "vertex toward its neighbours' centroid in its tangent plane) "
    "and go on in rounds, each ending where a triangle at a free "
    "vertex would fall below half the input's smallest angle, at "
    "most this many (sharing --max_iterations), until they stop "
    "lowering W; the result keeps its triangles above that floor.  "
    "minimize (and restore over free positions) also redoes from "
    "the input in such rounds (with "
    "--max_iterations of their own) a solve that left a triangle "
    "below the floor without a collapse, unless W fell below 1e-6 "
    "of the input's (W = 0: a sphere's or a plane's triangles may "
    "be thin).  fill also relaxes patches that converged on triangles below "
    "that floor (the report's relaxed_tangentially).  0 stops at "
    "the guard.");
WILLMORE_FLAG(
    double, relative_dt, 2.0,
    kMinimizeCommand | kRestoreCommand | kFillCommand | kCompareCommand,
    "The first time step of the semi-implicit "
    "scheme's adaptive flow to a steady state, in units of the squared "
    "mean edge length (so that results scale with the mesh).");
WILLMORE_FLAG(int32, num_threads, 0, kEveryCommand & ~kEnergyCommand,
              "Threads for Ceres (0: the hardware's).");
WILLMORE_FLAG(int32, fixed_rings, 1,
              kMinimizeCommand | kFlowCommand | kDenoiseCommand |
                  kCompareCommand,
              "With a fixed boundary, also hold this many rings of vertices "
              "next to it (G1: position and tangent); 0 holds the loop only.");
WILLMORE_FLAG(double, target_W, -1, kSolvingCommands | kCompareCommand,
              "Stop as soon as W falls to this (negative: off).");
WILLMORE_FLAG(double, max_time, 0, kEveryCommand & ~kEnergyCommand,
              "Stop after this many seconds (0: no limit).");
WILLMORE_FLAG(double, min_edge_ratio, 0.01, kSolvingCommands | kCompareCommand,
              "Stop before an edge at a free vertex becomes shorter than this "
              "fraction of the shortest such edge at the start, and keep the "
              "iterate before (termination EDGE_COLLAPSE): W does not see "
              "lengths, and can fall by collapsing an edge.  0: never.");
WILLMORE_PATH_FLAG(report, "", kWritingCommands, "Write a JSON report here.");
WILLMORE_PATH_FLAG(trace, "", kWritingCommands,
                   "Write the per-iteration trace as CSV here.");
WILLMORE_PATH_FLAG(
    render, "", kWritingCommands | kEnergyCommand,
    "Write a shaded picture of the result, coloured by W_v with a "
    "colour bar, to this .png (headless, through matplotlib).");
WILLMORE_FLAG(string, render_colour, "energy", kWritingCommands,
              "With --render: 'energy' colours the faces by W_v, 'grey' "
              "shades the plain surface (what a denoiser did).");
WILLMORE_FLAG(bool, render_before, false, kWritingCommands,
              "With --render: the input beside the result, on one colour "
              "scale.");

namespace willmore {
namespace cli {
namespace {

std::atomic<bool> interrupted{false};

extern "C" void OnInterrupt(int) { interrupted.store(true); }

void WriteFlags(const Command& command, JsonWriter* json) {
  json->Key("options").BeginObject();
  for (const std::string& name : FlagsOf(command)) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) continue;
    json->Key(name).String(info.current_value);
  }
  json->EndObject();
}

}  // namespace

const std::atomic<bool>* InterruptFlag() { return &interrupted; }

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
}

SolverOptions SolverOptionsFromFlags(const std::string& default_solver) {
  SolverOptions options;
  const std::string solver = FLAGS_solver.empty() || FLAGS_solver == "auto"
                                 ? default_solver
                                 : FLAGS_solver;
  if (!ParseSolver(solver, &options.solver)) {
    std::string names;
    for (const std::string& name : SolverNames())
      names += (names.empty() ? "" : ", ") + name;
    throw UsageError("--solver must be one of " + names + ", not '" + solver +
                     "'");
  }
  if (!ParseResidualForm(FLAGS_residual, &options.residual)) {
    throw UsageError(
        "--residual must be 'chord', 'scalar' or 'gradient', "
        "not '" +
        FLAGS_residual + "'");
  }
  if (options.residual == ResidualForm::kGradient &&
      IsCeresProblemSolver(options.solver) &&
      !IsTrustRegionSolver(options.solver)) {
    throw UsageError("--residual=gradient takes --solver=lm or dogleg, not " +
                     SolverName(options.solver) +
                     " (a line search would minimise |grad W|^2, not W)");
  }
  if (FLAGS_linear_solver == "cholesky") {
    options.linear_solver = TrustRegionLinearSolver::kSparseNormalCholesky;
  } else if (FLAGS_linear_solver == "cgnr") {
    options.linear_solver = TrustRegionLinearSolver::kCgnr;
  } else {
    throw UsageError("--linear_solver must be 'cholesky' or 'cgnr'");
  }
  if (options.solver == SolverKind::kDogleg &&
      options.linear_solver == TrustRegionLinearSolver::kCgnr) {
    throw UsageError(
        "--solver=dogleg needs --linear_solver=cholesky (Ceres' dogleg "
        "needs an exact factorisation; lm takes cgnr)");
  }
  if (FLAGS_sparse_backend == "suitesparse") {
    options.sparse_backend = SparseBackend::kSuiteSparse;
  } else if (FLAGS_sparse_backend == "eigen") {
    options.sparse_backend = SparseBackend::kEigen;
  } else {
    throw UsageError("--sparse_backend must be 'suitesparse' or 'eigen'");
  }
  if (!ParseSemiImplicitLinearSolver(FLAGS_semi_implicit_solver,
                                     &options.semi_implicit_solver)) {
    throw UsageError(
        "--semi_implicit_solver must be 'ldlt', 'lu' or 'bicgstab'");
  }
  if (FLAGS_num_threads < 0) throw UsageError("--num_threads must be >= 0");
  if (FLAGS_lbfgs_rank < 0) throw UsageError("--lbfgs_rank must be >= 0");
  options.lbfgs_rank = FLAGS_lbfgs_rank;
  options.lbfgs_eigenvalue_scaling = FLAGS_lbfgs_scaling;
  options.num_threads = FLAGS_num_threads;
  options.newton_hand_over = FLAGS_newton_hand_over;
  return options;
}

StoppingRules StoppingRulesFromFlags(int max_iterations) {
  if (max_iterations <= 0)
    throw UsageError("the iteration or step count must be > 0");
  if (FLAGS_max_time < 0) throw UsageError("--max_time must be >= 0");
  StoppingRules rules;
  rules.max_iterations = max_iterations;
  rules.max_time_seconds = FLAGS_max_time > 0 ? FLAGS_max_time : 1e30;
  rules.target_W = FLAGS_target_W >= 0 ? FLAGS_target_W : -1e300;
  if (!(FLAGS_min_edge_ratio >= 0 && FLAGS_min_edge_ratio < 1))
    throw UsageError("--min_edge_ratio must be in [0, 1)");
  rules.min_edge_ratio = FLAGS_min_edge_ratio;
  rules.interrupt = InterruptFlag();
  rules.on_progress = ShowProgressOnStderr();
  return rules;
}

void CheckOutputFlags() {
  if (FLAGS_output.empty()) throw UsageError("--output is required");
  const std::string extension = FileExtension(FLAGS_output);
  if (extension != "obj" && extension != "off" && extension != "ply") {
    throw UsageError("--output=" + FLAGS_output +
                     " must end in .obj, .off or .ply");
  }
  CheckOutputPath("output", FLAGS_output);
  if (!FLAGS_report.empty()) CheckOutputPath("report", FLAGS_report);
  if (!FLAGS_trace.empty()) CheckOutputPath("trace", FLAGS_trace);
  if (FLAGS_fixed_rings < 0) throw UsageError("--fixed_rings must be >= 0");
  if (!FLAGS_render.empty()) {
    if (FileExtension(FLAGS_render) != "png")
      throw UsageError("--render=" + FLAGS_render + " must end in .png");
    CheckOutputPath("render", FLAGS_render);
    CheckMatplotlib("--render");
  } else if (FLAGS_render_before) {
    throw UsageError("--render_before needs --render");
  }
  if (FLAGS_render_colour != "energy" && FLAGS_render_colour != "grey") {
    throw UsageError("--render_colour must be energy or grey");
  }
}

void WriteStages(const std::vector<SolveStage>& stages, JsonWriter* json) {
  if (stages.empty()) return;
  json->Key("stages").BeginArray();
  for (const SolveStage& stage : stages) {
    json->BeginObject();
    json->Key("solver").String(stage.solver);
    json->Key("first_iteration").Integer(stage.first_iteration);
    json->EndObject();
  }
  json->EndArray();
}

void WriteTrace(const std::vector<IterationRecord>& trace, JsonWriter* json) {
  json->BeginArray();
  for (const IterationRecord& r : trace) {
    json->BeginObject();
    json->Key("iteration").Integer(r.iteration);
    json->Key("W").Number(r.W);
    json->Key("gradient_norm").Number(r.gradient_norm);
    json->Key("step").Number(r.step);
    json->Key("accepted").Bool(r.accepted);
    json->Key("wall_time").Number(r.wall_time);
    json->EndObject();
  }
  json->EndArray();
}

namespace {

void WarnOfCollapsedEdges(const TriangleMesh& input,
                          const TriangleMesh& result) {
  // Flagged when an edge has become a thousandth of the median and a tenth
  // of the input's shortest (spot's horn, dogleg: 2.4e-2 of the median
  // after 400 iterations, 1.5e-5 after 800, against 9.1e-2 in the input).
  const EdgeLengthSummary before =
      SummarizeEdgeLengths(input.positions, input.triangles);
  const EdgeLengthSummary after =
      SummarizeEdgeLengths(result.positions, result.triangles);
  if (after.shortest < 1e-3 * after.median &&
      after.shortest < 0.1 * before.shortest) {
    LOG(WARNING) << FLAGS_output << ": an edge shrank to " << after.shortest
                 << " (the median is " << after.median
                 << ", the input's shortest " << before.shortest
                 << "): W fell by collapsing it; fewer iterations or "
                    "--target_W stop before that";
  }
}

}  // namespace

namespace {

// The listed triangles of `mesh`, as their own matrix.
Eigen::Matrix3Xi TrianglesOf(const TriangleMesh& mesh,
                             const std::vector<int>& which) {
  Eigen::Matrix3Xi triangles(3, which.size());
  for (size_t k = 0; k < which.size(); ++k)
    triangles.col(k) = mesh.triangles.col(which[k]);
  return triangles;
}

// The report's `changed_region`: the result's triangles that the input
// lacks (moved or added; compared by corner positions), their smallest
// angle, and that of the input's triangles the result lacks, in degrees
// (null where there are none), so that a user sees whether the region's
// triangles stayed sound.
void WriteChangedRegion(const TriangleMesh& input, const TriangleMesh& result,
                        JsonWriter* json) {
  const double degrees = 180 / M_PI;
  // AddedTriangles compares by corner positions: a fill's patches and a
  // restore's moved triangles alike.  With the same triangles (every command
  // but fill) a triangle changed when a corner moved.
  Eigen::Matrix3Xi after, before;
  if (input.positions.cols() == result.positions.cols() &&
      input.triangles.cols() == result.triangles.cols() &&
      input.triangles == result.triangles) {
    std::vector<int> moved;
    for (int t = 0; t < input.num_triangles(); ++t) {
      for (int c = 0; c < 3; ++c) {
        const int v = input.triangles(c, t);
        if (input.positions.col(v) != result.positions.col(v)) {
          moved.push_back(t);
          break;
        }
      }
    }
    after = TrianglesOf(result, moved);
    before = TrianglesOf(input, moved);
  } else {
    after = TrianglesOf(result, AddedTriangles(result, input));
    before = TrianglesOf(input, AddedTriangles(input, result));
  }
  json->Key("changed_region").BeginObject();
  json->Key("triangles").Integer(after.cols());
  json->Key("smallest_angle");
  if (after.cols() > 0) {
    json->Number(degrees * SmallestTriangleAngle(result.positions, after));
  } else {
    json->Null();
  }
  json->Key("input_smallest_angle");
  if (before.cols() > 0) {
    json->Number(degrees * SmallestTriangleAngle(input.positions, before));
  } else {
    json->Null();
  }
  json->EndObject();
}

}  // namespace

void WriteResults(const Command& command, const TriangleMesh& input,
                  const MeshTopology& topology, const WillmoreEnergy& energy,
                  const TriangleMesh& result, const SolveSummary& summary) {
  WriteResults(command, input, topology, energy, result, topology, energy,
               summary, nullptr);
}

void WriteResults(const Command& command, const TriangleMesh& input,
                  const MeshTopology& input_topology,
                  const WillmoreEnergy& input_energy,
                  const TriangleMesh& result, const MeshTopology& topology,
                  const WillmoreEnergy& energy, const SolveSummary& summary,
                  const std::function<void(JsonWriter*)>& extra_keys) {
  // The solve is over: its last progress line stays, above what follows.
  StderrDisplay().EndLine();
  WarnOfCollapsedEdges(input, result);
  std::map<std::string, Eigen::VectorXd> scalars;
  if (FileExtension(FLAGS_output) == "ply") {
    scalars["quality"] = energy.VertexEnergies(result.positions);
  }
  WriteMesh(FLAGS_output, result, scalars);
  if (!FLAGS_render.empty()) {
    const Eigen::VectorXd after = energy.VertexEnergies(result.positions);
    const std::vector<double> after_values(after.data(),
                                           after.data() + after.size());
    std::vector<double> before_values;
    if (FLAGS_render_before) {
      const Eigen::VectorXd before =
          input_energy.VertexEnergies(input.positions);
      before_values.assign(before.data(), before.data() + before.size());
    }
    char title[256];
    std::snprintf(title, sizeof(title), "willmore %s: W %.6g -> %.6g",
                  command.name.c_str(), input_energy.Evaluate(input.positions),
                  energy.Evaluate(result.positions));
    RenderMesh(result, after_values, FLAGS_render_before ? &input : nullptr,
               FLAGS_render_before ? &before_values : nullptr, title,
               FLAGS_render,
               FLAGS_render_colour == "grey" ? MeshColouring::kGrey
                                             : MeshColouring::kEnergy);
  }
  if (!FLAGS_report.empty()) {
    JsonWriter json(2);
    json.BeginObject();
    json.Key("command").String(command.name);
    json.Key("input").String(FLAGS_input);
    json.Key("output").String(FLAGS_output);
    WriteFlags(command, &json);
    json.Key("input_energy").BeginObject();
    WriteEnergyKeys(FLAGS_input, input, input_topology, input_energy, &json);
    json.EndObject();
    json.Key("result_energy").BeginObject();
    WriteEnergyKeys(FLAGS_output, result, topology, energy, &json);
    json.EndObject();
    WriteChangedRegion(input, result, &json);
    if (extra_keys) extra_keys(&json);
    json.Key("termination").String(ToString(summary.termination));
    json.Key("message").String(summary.message);
    json.Key("restored_best_iterate").Bool(summary.restored_best_iterate);
    json.Key("residual_evaluations").Integer(summary.residual_evaluations);
    json.Key("jacobian_evaluations").Integer(summary.jacobian_evaluations);
    if (summary.constraints) WriteConstraintReport(*summary.constraints, &json);
    WriteStages(summary.stages, &json);
    json.Key("timings").BeginObject();
    json.Key("evaluation").Number(summary.evaluation_time);
    json.Key("linear_solve").Number(summary.linear_solver_time);
    json.Key("total").Number(summary.total_time);
    json.EndObject();
    json.Key("trace");
    WriteTrace(summary.trace, &json);
    json.EndObject();
    WriteFileAtomically(FLAGS_report, json.text() + "\n");
  }
  if (!FLAGS_trace.empty()) {
    std::string csv = "iteration,W,gradient_norm,step,accepted,wall_time\n";
    char line[256];
    for (const IterationRecord& r : summary.trace) {
      std::snprintf(line, sizeof(line), "%d,%.17g,%.17g,%.17g,%d,%.6f\n",
                    r.iteration, r.W, r.gradient_norm, r.step,
                    r.accepted ? 1 : 0, r.wall_time);
      csv += line;
    }
    WriteFileAtomically(FLAGS_trace, csv);
  }
}

}  // namespace cli
}  // namespace willmore
