// Time to a target energy for every solver, on the test inputs.
//
//   build/tools/solver_benchmark
//   [--case_name=ico4|sphere642|sphere41k|spot|all]
//                                [--solvers=a,b] [--max_time=S]
//
// ico4: the icosahedron split linearly four times (2562 vertices), to
//   W < 1e-7.
// sphere642: an icosphere of 3 projected levels (642 vertices) with radial
//   noise of relative amplitude 0.03 (0.2 edge lengths, seed 1), to
//   W < 1e-10 (Newton's target; the "noisy 642-vertex sphere").
// sphere41k: an icosphere of 6 projected levels (40,962 vertices) with
//   radial noise of relative amplitude 0.0095 (seed 1; W0 = 28070, the
//   issue's sphere had 27994), to W/2 = 0.0127.
// spot: a restoration, data/spot.obj (2930 vertices) with the vertices within
//   0.15 of a horn's tip free and the rest held (configs/spot-restore.flags),
//   to W <= 559.5: 0.1% above the lowest W found there (558.940, dogleg on
//   the chord residual after 3000 iterations), which it reaches only by
//   shrinking an edge to 4e-9; no edge has shrunk when W passes 559.5.
// Prints one table row per solver: final W, iterations, time, and the time
// at which the target was first reached (from the trace).
#include <gflags/gflags.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "../src/cli/allocator_tuning.h"
#include "willmore/mesh_io.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"
#include "willmore/vertex_selection.h"

DEFINE_string(case_name, "all", "ico4, sphere642, sphere41k, spot or all");
DEFINE_string(data_dir, "data", "the project's data folder (for spot)");
DEFINE_string(solvers,
              "newton,preconditioned-lbfgs,semi-implicit,lm,dogleg,lbfgs,ncg,"
              "gradient-lbfgs,gradient-ncg",
              "comma-separated solver names");
DEFINE_string(residuals, "chord",
              "comma-separated residual forms for Ceres solvers (chord, "
              "scalar; gradient for lm and dogleg)");
DEFINE_double(target, -1,
              "target W in place of the case's (negative: the case's own; "
              "ico4's Newton target is 1e-12)");
DEFINE_double(max_time, 30, "time cap per run, seconds");
DEFINE_int32(max_iterations, 2000, "iteration cap per run");
DEFINE_int32(num_threads, 0, "threads (0: hardware)");
DEFINE_string(semi_implicit_solver, "ldlt", "lu, ldlt or bicgstab");
DEFINE_string(sparse, "suitesparse", "suitesparse or eigen (trust region)");
DEFINE_string(ncg, "fletcher-reeves",
              "fletcher-reeves, polak-ribiere or hestenes-stiefel");
DEFINE_string(linear_solver, "cholesky", "cholesky or cgnr (trust region)");
DEFINE_bool(newton_hand_over, true,
            "lm and dogleg on the chord residual hand over to newton "
            "(SolverOptions::newton_hand_over)");
DEFINE_double(preconditioner_shift, 1e-4,
              "mu of the bi-Laplace preconditioner (preconditioned-*)");

namespace willmore {
namespace {

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');)
    parts.push_back(part);
  return parts;
}

// `fixed`: the held vertices (empty: none).
void RunCase(const std::string& name, const TriangleMesh& mesh, double target_W,
             std::vector<char> fixed = {}) {
  const MeshTopology topology = BuildTopology(mesh);
  EnergyOptions energy_options;
  energy_options.num_threads = FLAGS_num_threads;
  const WillmoreEnergy energy(topology, energy_options);
  if (fixed.empty()) fixed.assign(mesh.num_vertices(), 0);
  const long num_free = std::count(fixed.begin(), fixed.end(), 0);
  if (FLAGS_target >= 0) target_W = FLAGS_target;
  std::printf("\n%s: %d vertices (%ld free), W0 = %.6g, target W <= %.4g\n",
              name.c_str(), mesh.num_vertices(), num_free,
              energy.Evaluate(mesh.positions), target_W);
  std::printf(
      "| solver | residual | final W | iterations | evaluations "
      "(cost/gradient) | time (s) | time to target "
      "(s) | final / first grad W | termination |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& solver_name : Split(FLAGS_solvers)) {
    SolverOptions options;
    if (!ParseSolver(solver_name, &options.solver)) {
      std::fprintf(stderr, "unknown solver %s\n", solver_name.c_str());
      continue;
    }
    options.num_threads = FLAGS_num_threads;
    options.newton_hand_over = FLAGS_newton_hand_over;
    options.preconditioner_shift = FLAGS_preconditioner_shift;
    ParseSemiImplicitLinearSolver(FLAGS_semi_implicit_solver,
                                  &options.semi_implicit_solver);
    if (FLAGS_sparse == "eigen") options.sparse_backend = SparseBackend::kEigen;
    if (FLAGS_ncg == "polak-ribiere") options.ncg_type = ceres::POLAK_RIBIERE;
    if (FLAGS_ncg == "hestenes-stiefel")
      options.ncg_type = ceres::HESTENES_STIEFEL;
    if (FLAGS_linear_solver == "cgnr")
      options.linear_solver = TrustRegionLinearSolver::kCgnr;
    const bool uses_residual = IsCeresProblemSolver(options.solver);
    for (const std::string& residual :
         Split(uses_residual ? FLAGS_residuals : "-")) {
      if (uses_residual) ParseResidualForm(residual, &options.residual);
      if (options.residual == ResidualForm::kGradient &&
          !IsTrustRegionSolver(options.solver))
        continue;  // the gradient equations are for lm and dogleg
      StoppingRules rules;
      rules.max_iterations = FLAGS_max_iterations;
      rules.max_time_seconds = FLAGS_max_time;
      rules.target_W = target_W;
      Eigen::Matrix3Xd x = mesh.positions;
      const SolveSummary s = Minimize(energy, fixed, options, rules, &x);
      double reached = -1;
      for (const IterationRecord& r : s.trace) {
        if (r.W <= target_W) {
          reached = r.wall_time;
          break;
        }
      }
      char reached_text[32] = "-";
      if (reached >= 0)
        std::snprintf(reached_text, sizeof(reached_text), "%.3f", reached);
      // |grad W| at the result against the start's.
      Eigen::Matrix3Xd g0, g1;
      energy.Evaluate(mesh.positions, &g0);
      energy.Evaluate(x, &g1);
      double n0 = 0, n1 = 0;
      for (int v = 0; v < mesh.num_vertices(); ++v) {
        if (fixed[v]) continue;
        n0 += g0.col(v).squaredNorm();
        n1 += g1.col(v).squaredNorm();
      }
      std::printf("| %s | %s | %.4g | %d | %d/%d | %.3f | %s | %.1e | %s |\n",
                  solver_name.c_str(), residual.c_str(), s.final_W,
                  static_cast<int>(s.trace.size()) - 1, s.residual_evaluations,
                  s.jacobian_evaluations, s.total_time, reached_text,
                  std::sqrt(n1 / n0), ToString(s.termination).c_str());
      std::fflush(stdout);
    }
  }
}

}  // namespace
}  // namespace willmore

int main(int argc, char** argv) {
  willmore::RestartWithHugePages(argv);  // before gflags removes the flags
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  using namespace willmore;
  KeepLargeAllocationsOnTheHeap();
  if (FLAGS_case_name == "all" || FLAGS_case_name == "ico4") {
    RunCase("ico4", SubdividedIcosahedron(4), 1e-7);
  }
  if (FLAGS_case_name == "all" || FLAGS_case_name == "sphere642") {
    RunCase("sphere642", NoisyIcosphere(3, 0.03, 1), 1e-10);
  }
  if (FLAGS_case_name == "all" || FLAGS_case_name == "sphere41k") {
    RunCase("sphere41k", NoisySphere41k(), 2 * 0.0127);
  }
  if (FLAGS_case_name == "all" || FLAGS_case_name == "spot") {
    TriangleMesh spot;
    try {
      spot = ReadMesh(FLAGS_data_dir + "/spot.obj");
    } catch (const std::exception& error) {
      std::fprintf(stderr, "solver_benchmark: %s\n", error.what());
      return 1;
    }
    const std::vector<char> free = FreeVerticesInSphere(
        spot, Eigen::Vector3d(0.17745, 0.953646, -0.260405), 0.15);
    std::vector<char> fixed(free.size());
    for (size_t v = 0; v < free.size(); ++v) fixed[v] = !free[v];
    RunCase("spot", spot, 559.5, fixed);
  }
  return 0;
}
