// How the steps scale with the mesh: noisy icospheres of 5 to 9 levels
// (10,242 to 2,621,442 vertices).
//
//   build/tools/scaling_benchmark [--min_level=5] [--max_level=8]
//                                 [--max_ldlt_level=7]
//
// For each mesh (radial noise of 0.2 edge lengths, seed 1):
//   ceres bytes/vertex  memory allocated by building the backward-Euler
//                       Ceres problem (one chord residual per diamond, one
//                       proximal residual per vertex), per vertex;
//   BE step             one backward-Euler step of dt = 2 h^2: Ceres LM with
//                       CGNR, 5 iterations;
//   semi-implicit step  one step (I/dt + K) dX = -grad W with CG (and with
//                       LDL^T up to --max_ldlt_level: a direct factorisation
//                       grows faster than linearly);
//   minimize            the default `willmore minimize` on it (auto:
//                       preconditioned-lbfgs), --minimize_iterations
//                       iterations: its set-up (to the first record: the
//                       bi-Laplace preconditioner's factorisation, mostly)
//                       and its time an iteration after that;
// and the peak resident memory of the process so far.  Times per vertex are
// in microseconds.
#include <gflags/gflags.h>
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "../src/cli/allocator_tuning.h"
#include "ceres_driver.h"
#include "willmore/minimizer.h"
#include "willmore/semi_implicit.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/willmore_problem.h"

DEFINE_int32(min_level, 5, "smallest icosphere level");
DEFINE_int32(max_level, 8, "largest icosphere level (9: 2.6M vertices)");
DEFINE_int32(max_ldlt_level, 7, "largest level timed with LDL^T");
DEFINE_int32(minimize_iterations, 10,
             "iterations of the default minimize timed (0: skip it)");
DEFINE_bool(spatial_order, true,
            "renumber the vertices along a Morton (Z-order) curve first, as a "
            "mesh from a scanner or a mesher usually is; the icosphere's own "
            "numbering (each level's midpoints appended) scatters neighbours "
            "across memory");

namespace willmore {
namespace {

// Bytes the allocator has handed out and not taken back (glibc's
// mallinfo2: heap blocks in use plus mmap'd blocks), unaffected by the
// reuse of freed memory that makes resident-set deltas unreliable.
double AllocatedBytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks) + static_cast<double>(info.hblkhd);
}

double PeakResidentBytes() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024.0;
}

// The mesh with its vertices renumbered by the Morton code of their
// positions (21 bits a coordinate) and its triangles sorted by their first
// new vertex.
TriangleMesh SpatiallyOrdered(const TriangleMesh& mesh) {
  const Eigen::Vector3d lo = mesh.positions.rowwise().minCoeff();
  const Eigen::Vector3d hi = mesh.positions.rowwise().maxCoeff();
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
  };
  std::vector<std::pair<std::uint64_t, int>> keys(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    std::uint64_t code = 0;
    for (int c = 0; c < 3; ++c) {
      const double t = (mesh.positions(c, v) - lo[c]) / (hi[c] - lo[c]);
      code |= spread(static_cast<std::uint64_t>(t * 2097151.0)) << c;
    }
    keys[v] = {code, v};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<int> new_index(mesh.num_vertices());
  TriangleMesh result;
  result.positions.resize(3, mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    new_index[keys[i].second] = i;
    result.positions.col(i) = mesh.positions.col(keys[i].second);
  }
  std::vector<std::array<int, 3>> triangles(mesh.num_triangles());
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    std::array<int, 3> tri;
    for (int s = 0; s < 3; ++s) tri[s] = new_index[mesh.triangles(s, t)];
    // Rotate (keeping the orientation) so that the smallest comes first.
    while (tri[0] > tri[1] || tri[0] > tri[2]) tri = {tri[1], tri[2], tri[0]};
    triangles[t] = tri;
  }
  std::sort(triangles.begin(), triangles.end());
  result.triangles.resize(3, mesh.num_triangles());
  for (int t = 0; t < mesh.num_triangles(); ++t)
    result.triangles.col(t) << triangles[t][0], triangles[t][1],
        triangles[t][2];
  return result;
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

void RunLevel(int level) {
  const double edge = 1.1 * std::pow(0.5, level);
  TriangleMesh mesh = NoisyIcosphere(level, 0.2 * edge, 1);
  if (FLAGS_spatial_order) mesh = SpatiallyOrdered(mesh);
  const int n = mesh.num_vertices();
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(n, 0);
  const double dt = 2 * MeanInteriorEdgeLengthSquared(energy, mesh.positions);

  // Backward Euler: the Ceres problem and one step.
  Eigen::Matrix3Xd x = mesh.positions;
  const Eigen::Matrix3Xd target = mesh.positions;
  const double before = AllocatedBytes();
  double ceres_bytes = 0, be_seconds = 0;
  {
    WillmoreProblem problem(energy, fixed, ResidualForm::kChord, &x);
    problem.AddProximalTerms(&target, &dt);
    ceres_bytes = AllocatedBytes() - before;
    SolverOptions options;
    options.solver = SolverKind::kLevenbergMarquardt;
    options.linear_solver = TrustRegionLinearSolver::kCgnr;
    ceres::Solver::Options o = CeresSolverOptions(options, 5);
    ceres::Solver::Summary summary;
    const auto start = std::chrono::steady_clock::now();
    ceres::Solve(o, &problem.problem(), &summary);
    be_seconds = Seconds(start);
  }

  // Semi-implicit steps.
  auto semi_implicit = [&](SemiImplicitLinearSolver solver) {
    SemiImplicitStepper stepper(energy, fixed, solver);
    Eigen::Matrix3Xd out;
    double linear = 0;
    const auto start = std::chrono::steady_clock::now();
    stepper.Step(mesh.positions, dt, &out, &linear);
    return Seconds(start);
  };
  const double cg = semi_implicit(SemiImplicitLinearSolver::kConjugateGradient);
  const double ldlt = level <= FLAGS_max_ldlt_level
                          ? semi_implicit(SemiImplicitLinearSolver::kLdlt)
                          : -1;
  // The default minimize: its set-up and its time an iteration.
  char minimize_text[2][64] = {"-", "-"};
  if (FLAGS_minimize_iterations > 0) {
    SolverOptions options;
    options.solver = AutomaticSolver(energy, fixed, mesh.positions);
    StoppingRules rules;
    rules.max_iterations = FLAGS_minimize_iterations;
    Eigen::Matrix3Xd y = mesh.positions;
    const SolveSummary summary = Minimize(energy, fixed, options, rules, &y);
    const double setup = summary.trace.front().wall_time;
    const int iterations = static_cast<int>(summary.trace.size()) - 1;
    const double each =
        iterations > 0 ? (summary.trace.back().wall_time - setup) / iterations
                       : 0;
    std::snprintf(minimize_text[0], sizeof(minimize_text[0]), "%.3f (%.2f)",
                  setup, 1e6 * setup / n);
    std::snprintf(minimize_text[1], sizeof(minimize_text[1]), "%.3f (%.2f)",
                  each, 1e6 * each / n);
  }
  char ldlt_text[64] = "-";
  if (ldlt >= 0)
    std::snprintf(ldlt_text, sizeof(ldlt_text), "%.3f (%.2f)", ldlt,
                  1e6 * ldlt / n);
  std::printf(
      "| %d | %d | %.0f | %.3f (%.2f) | %.3f (%.2f) | %s | %s | %s | %.0f |\n",
      level, n, ceres_bytes / n, be_seconds, 1e6 * be_seconds / n, cg,
      1e6 * cg / n, ldlt_text, minimize_text[0], minimize_text[1],
      PeakResidentBytes() / (1 << 20));
  std::fflush(stdout);
}

}  // namespace
}  // namespace willmore

int main(int argc, char** argv) {
  willmore::RestartWithHugePages(argv);  // before gflags removes the flags
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  willmore::KeepLargeAllocationsOnTheHeap();
  std::printf(
      "| level | vertices | ceres bytes/vertex | BE step s (us/vertex) | "
      "semi-implicit CG step s (us/vertex) | semi-implicit LDL^T step s "
      "(us/vertex) | minimize set-up s (us/vertex) | minimize s/iteration "
      "(us/vertex) | peak RSS MiB |\n|---|---|---|---|---|---|---|---|---|\n");
  for (int level = FLAGS_min_level; level <= FLAGS_max_level; ++level)
    willmore::RunLevel(level);
  return 0;
}
