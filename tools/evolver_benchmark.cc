// Side by side with Surface Evolver (Debian's evolver-nox, installed by
// tools/evolver_benchmark.sh): the same mesh, the same energy
// (circle_willmore, whose value is W_bobenko = W / 2), the same target.
//
//   build/tools/evolver_benchmark [--case_name=ico4|sphere41k|all]
//       [--solvers=semi-implicit,gradient-ncg] [--evolver=evolver-nox-d]
//
// ico4: the icosahedron split linearly four times, to W < 1e-7.
// sphere41k: the noisy 40,962-vertex icosphere of solver_benchmark, to
//   W_bobenko = 0.0127.
// Evolver runs conjugate gradient (`U`, then `g 1` until the target or
// --max_evolver_iterations); its time is Evolver's own clock around that
// loop (the datafile's loading excluded), ours is the solve (the mesh
// already in memory).  Prints one row per solver, with the ratio.
#include <gflags/gflags.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../src/cli/allocator_tuning.h"
#include "evolver_format.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

DEFINE_string(case_name, "all", "ico4, sphere41k or all");
DEFINE_string(solvers, "preconditioned-lbfgs,semi-implicit,gradient-ncg",
              "our solvers to time");
DEFINE_string(evolver, "evolver-nox-d", "the Evolver executable");
DEFINE_int32(max_evolver_iterations, 3000, "cap on Evolver's g steps");
DEFINE_double(max_time, 120, "time cap per run of ours, seconds");
DEFINE_int32(num_threads, 0, "threads of our energy (0: the hardware's)");
DEFINE_bool(lbfgs_scaling, false,
            "SolverOptions::lbfgs_eigenvalue_scaling for our LBFGS solvers");

namespace willmore {
namespace {

struct EvolverResult {
  bool ok = false;
  int iterations = 0;
  double seconds = 0;
  double W_bobenko = 0;
  double initial_W_bobenko = 0;  // checks the converter against ours
};

EvolverResult RunEvolver(const TriangleMesh& mesh, double target_W_bobenko) {
  char folder[] = "/tmp/willmore-evolver-XXXXXX";
  EvolverResult result;
  if (!mkdtemp(folder)) return result;
  const std::string data = std::string(folder) + "/mesh.fe";
  const std::string commands = std::string(folder) + "/commands.txt";
  std::ofstream(data) << EvolverDatafile(mesh);
  std::ofstream(commands)
      << "quiet on\nprintf \"START %.17g\\n\", willmore.value\n"
      << "U\nitcount := 0\nt0 := clock\n"
      << "while willmore.value > " << target_W_bobenko << " and itcount < "
      << FLAGS_max_evolver_iterations << " do { g 1; itcount := itcount + 1 }\n"
      << "printf \"RESULT %d %.6f %.17g\\n\", itcount, clock - t0, "
         "willmore.value\nq\n";
  const std::string command =
      FLAGS_evolver + " -f " + commands + " " + data + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe) {
    char line[4096];
    while (std::fgets(line, sizeof(line), pipe)) {
      const char* start = std::strstr(line, "START ");
      if (start) std::sscanf(start, "START %lf", &result.initial_W_bobenko);
      const char* at = std::strstr(line, "RESULT ");
      if (at && std::sscanf(at, "RESULT %d %lf %lf", &result.iterations,
                            &result.seconds, &result.W_bobenko) == 3) {
        result.ok = true;
      }
    }
    pclose(pipe);
  }
  std::remove(data.c_str());
  std::remove(commands.c_str());
  rmdir(folder);
  return result;
}

void RunCase(const std::string& name, const TriangleMesh& mesh,
             double target_W) {
  EnergyOptions energy_options;
  energy_options.num_threads = FLAGS_num_threads;
  const WillmoreEnergy energy(BuildTopology(mesh), energy_options);
  std::printf(
      "\n%s: %d vertices, W0 = %.6g, target W <= %.4g (W_bobenko <= "
      "%.4g)\n",
      name.c_str(), mesh.num_vertices(), energy.Evaluate(mesh.positions),
      target_W, target_W / 2);
  const EvolverResult evolver = RunEvolver(mesh, target_W / 2);
  if (!evolver.ok) {
    std::printf("Evolver (%s) did not run or print its result\n",
                FLAGS_evolver.c_str());
  } else {
    std::printf(
        "Evolver: initial W_bobenko %.12g (ours %.12g); CG %d iterations, "
        "%.3f s, W_bobenko %.6g%s\n",
        evolver.initial_W_bobenko, energy.Evaluate(mesh.positions) / 2,
        evolver.iterations, evolver.seconds, evolver.W_bobenko,
        evolver.W_bobenko <= target_W / 2 ? "" : " (target not reached)");
  }
  std::printf(
      "| solver | final W_bobenko | iterations | time (s) | Evolver / "
      "ours |\n|---|---|---|---|---|\n");
  std::stringstream list(FLAGS_solvers);
  for (std::string solver; std::getline(list, solver, ',');) {
    SolverOptions options;
    options.num_threads = FLAGS_num_threads;
    options.lbfgs_eigenvalue_scaling = FLAGS_lbfgs_scaling;
    if (!ParseSolver(solver, &options.solver)) {
      std::fprintf(stderr, "unknown solver %s\n", solver.c_str());
      continue;
    }
    StoppingRules rules;
    rules.max_iterations = 100000;
    rules.max_time_seconds = FLAGS_max_time;
    rules.target_W = target_W;
    Eigen::Matrix3Xd x = mesh.positions;
    const SolveSummary s = Minimize(
        energy, std::vector<char>(mesh.num_vertices(), 0), options, rules, &x);
    double reached = s.total_time;
    for (const IterationRecord& r : s.trace) {
      if (r.W <= target_W) {
        reached = r.wall_time;
        break;
      }
    }
    std::printf("| %s | %.6g | %d | %.3f | %s |\n", solver.c_str(),
                s.final_W / 2, static_cast<int>(s.trace.size()) - 1, reached,
                evolver.ok && s.final_W <= target_W
                    ? std::to_string(evolver.seconds / reached).c_str()
                    : "-");
    std::fflush(stdout);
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
  if (FLAGS_case_name == "all" || FLAGS_case_name == "sphere41k") {
    RunCase("sphere41k", NoisySphere41k(), 2 * 0.0127);
  }
  return 0;
}
