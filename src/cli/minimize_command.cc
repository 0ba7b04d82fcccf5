// willmore minimize: a Willmore surface from a mesh, by any solver.
#include <glog/logging.h>

#include <algorithm>
#include <iostream>

#include "command_registry.h"
#include "common_flags.h"
#include "energy_report.h"
#include "solve_flags.h"
#include "willmore/json_writer.h"
#include "willmore/minimizer.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"

DEFINE_double(dt, 1e-2,
              "flow: the time step; minimize: the first time step of the "
              "semi-implicit scheme's adaptive flow to a steady state.");

namespace willmore {
namespace cli {

// Prints the result's energy keys and the termination as one JSON line.
int PrintOutcome(const std::string& output, const TriangleMesh& result,
                 const MeshTopology& topology, const WillmoreEnergy& energy,
                 const SolveSummary& summary) {
  JsonWriter json;
  json.BeginObject();
  WriteEnergyKeys(output, result, topology, energy, &json);
  json.Key("termination").String(summary.termination);
  json.Key("iterations")
      .Integer(static_cast<long long>(summary.trace.size()) - 1);
  json.Key("total_time").Number(summary.total_time);
  json.EndObject();
  std::cout << json.text() << std::endl;
  return summary.termination == "interrupted" ? 130 : 0;
}

int RunMinimizeCommand() {
  EnergyOptions energy_options = EnergyOptionsFromFlags();
  energy_options.num_threads = FLAGS_num_threads;
  const bool automatic = FLAGS_solver.empty() || FLAGS_solver == "auto";
  SolverOptions solver =
      SolverOptionsFromFlags(automatic ? "semi-implicit" : FLAGS_solver);
  if (!(FLAGS_dt > 0)) throw UsageError("--dt must be > 0");
  solver.initial_dt = FLAGS_dt;
  const StoppingRules rules = StoppingRulesFromFlags(FLAGS_max_iterations);
  CheckOutputFlags();
  MeshRepairReport repair;
  const TriangleMesh input = LoadInputMesh(&repair);
  const MeshTopology topology = BuildTopology(input);
  const WillmoreEnergy energy(topology, energy_options);
  const std::vector<char> fixed =
      FixedVerticesFor(topology, energy_options, FLAGS_fixed_rings);
  if (std::count(fixed.begin(), fixed.end(), 0) == 0) {
    throw UsageError(FLAGS_input + ": no vertex is free to move");
  }
  if (automatic) {
    // Chosen by measurement (README, "Choosing a solver"): the semi-implicit
    // scheme is fastest on closed meshes with no cocircular diamond (ico4 in
    // 0.11 s), but stalls at cone points (beta = 0: cocircular diamonds,
    // free boundaries flattening out), where dogleg on the smooth chord
    // residual keeps going (the free cathead to W = 2e-9).
    const bool smooth_closed =
        topology.is_closed() &&
        energy.Statistics(input.positions).cocircular_edges == 0;
    solver.solver =
        smooth_closed ? SolverKind::kSemiImplicit : SolverKind::kDogleg;
    LOG(INFO) << "--solver=auto chose " << SolverName(solver.solver);
  }
  InstallInterruptHandlers();
  TriangleMesh result = input;
  const SolveSummary summary =
      Minimize(energy, fixed, solver, rules, &result.positions);
  WriteResults(*FindCommand("minimize"), input, topology, energy, result,
               summary);
  return PrintOutcome(FLAGS_output, result, topology, energy, summary);
}

}  // namespace cli
}  // namespace willmore
