// Flags shared by the commands that move vertices (minimize, flow), and the
// report they write.
#ifndef WILLMORE_CLI_SOLVE_FLAGS_H_
#define WILLMORE_CLI_SOLVE_FLAGS_H_

#include <gflags/gflags.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "json_writer.h"
#include "willmore/mesh.h"
#include "willmore/minimizer.h"
#include "willmore/topology.h"

DECLARE_string(output);
DECLARE_string(solver);
DECLARE_string(residual);
DECLARE_string(linear_solver);
DECLARE_string(sparse_backend);
DECLARE_string(semi_implicit_solver);
DECLARE_int32(max_iterations);
DECLARE_int32(relax_rounds);
DECLARE_double(relative_dt);
DECLARE_int32(num_threads);
DECLARE_int32(fixed_rings);
DECLARE_double(target_W);
DECLARE_double(max_time);
DECLARE_string(report);
DECLARE_string(trace);
DECLARE_string(render);
DECLARE_bool(render_before);

namespace willmore {
namespace cli {

struct Command;

// Set by SIGINT and SIGTERM once InstallInterruptHandlers has run.
const std::atomic<bool>* InterruptFlag();
void InstallInterruptHandlers();

// --solver and friends; `default_solver` applies when --solver is empty.
SolverOptions SolverOptionsFromFlags(const std::string& default_solver);
StoppingRules StoppingRulesFromFlags(int max_iterations);

// Checks --output, --report and --trace before any work starts.
void CheckOutputFlags();

// The per-iteration trace as a JSON array (iteration, W, gradient_norm,
// step, accepted, wall_time), the value of the key just written.
void WriteTrace(const std::vector<IterationRecord>& trace, JsonWriter* json);
// "stages": the solvers of a staged solve in turn, each with its first
// iteration (lm and dogleg handing over to newton); nothing if empty.
void WriteStages(const std::vector<SolveStage>& stages, JsonWriter* json);

// Writes the mesh, the report (--report) and the trace (--trace).
void WriteResults(const Command& command, const TriangleMesh& input,
                  const MeshTopology& topology, const WillmoreEnergy& energy,
                  const TriangleMesh& result, const SolveSummary& summary);
// The same where the result has another topology than the input (fill);
// `extra_keys`, if set, adds keys to the report's top-level object.
void WriteResults(const Command& command, const TriangleMesh& input,
                  const MeshTopology& input_topology,
                  const WillmoreEnergy& input_energy,
                  const TriangleMesh& result, const MeshTopology& topology,
                  const WillmoreEnergy& energy, const SolveSummary& summary,
                  const std::function<void(JsonWriter*)>& extra_keys);

// Prints the result's energy keys and the termination as one JSON line on
// stdout; returns the exit status (130 when interrupted, else 0).
int PrintOutcome(const std::string& output, const TriangleMesh& result,
                 const MeshTopology& topology, const WillmoreEnergy& energy,
                 const SolveSummary& summary);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_SOLVE_FLAGS_H_
