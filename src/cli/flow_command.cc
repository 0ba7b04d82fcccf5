// willmore flow: discrete Willmore flow in time.
#include <glog/logging.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "command_registry.h"
#include "common_flags.h"
#include "constraint_flags.h"
#include "solve_flags.h"
#include "willmore/flow.h"
#include "willmore/flow_checkpoint.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"

WILLMORE_FLAG(double, dt, 1e-2, kFlowCommand,
              "The time step (in the mesh's units of length squared).");
WILLMORE_FLAG(string, integrator, "semi-implicit", kFlowCommand,
              "backward-euler (a Ceres solve per step), semi-implicit (the "
              "paper's linearised step), forward-euler, or "
              "preconditioned-gradient (gradient flow in the metric "
              "(I + kappa L)^2: the L^2 flow on smooth modes, preconditioned "
              "on the noise).");
WILLMORE_FLAG(double, metric_strength, 3, kFlowCommand,
              "preconditioned-gradient: kappa, how far (in edges) the metric "
              "reaches.");
WILLMORE_FLAG(int32, steps, 10, kFlowCommand,
              "Number of time steps (accepted or rejected).");
WILLMORE_FLAG(bool, adaptive_dt, false, kFlowCommand,
              "Double dt after a step that lowers W; otherwise reject the step "
              "and quarter dt.");
WILLMORE_FLAG(bool, step_control, true, kFlowCommand,
              "Without --adaptive_dt: a step that does not lower W is "
              "rejected and retried at dt / 4, which doubles back up to --dt "
              "after each accepted step (Willmore flow is a gradient flow: a "
              "step that raises W has outrun the scheme).  false: every step "
              "is taken.");
WILLMORE_FLAG(int32, relax_iterations, 3, kFlowCommand,
              "Once the smallest angle at a free vertex has fallen below "
              "half the input's, after each accepted step move every free "
              "vertex halfway to its neighbours' centroid in its tangent "
              "plane this many times (W sees circles, not lengths, and the "
              "flow otherwise slides vertices until triangles degenerate); "
              "0: never.  A mesh that cannot be oriented relaxes too (each "
              "vertex star's normal is oriented on its own).");
WILLMORE_FLAG(int32, inner_iterations, 50, kFlowCommand,
              "backward-euler: Ceres iterations per step.");
WILLMORE_FLAG(int32, snapshot_every, 0, kFlowCommand,
              "Write the mesh every this many accepted steps.");
WILLMORE_PATH_FLAG(snapshot_dir, "", kFlowCommand,
                   "Folder for the snapshots (must exist).");
WILLMORE_PATH_FLAG(
    checkpoint, "", kFlowCommand,
    "Write the flow's whole state here every --checkpoint_every steps "
    "and when stopped by a signal.");
WILLMORE_FLAG(int32, checkpoint_every, 10, kFlowCommand,
              "Steps between checkpoints.");
WILLMORE_PATH_FLAG(
    resume, "", kFlowCommand,
    "Continue the flow from this checkpoint (of the same --input); "
    "--steps still counts from the start.");

namespace willmore {
namespace cli {

namespace {}  // namespace

int RunFlowCommand() {
  EnergyOptions energy_options = EnergyOptionsFromFlags();
  energy_options.num_threads = FLAGS_num_threads;
  FlowOptions flow;
  if (!ParseIntegrator(FLAGS_integrator, &flow.integrator)) {
    throw UsageError(
        "--integrator must be backward-euler, semi-implicit, forward-euler "
        "or preconditioned-gradient");
  }
  flow.solver = SolverOptionsFromFlags("lm");
  if (flow.integrator == Integrator::kBackwardEuler &&
      !IsCeresProblemSolver(flow.solver.solver)) {
    throw UsageError(
        "--integrator=backward-euler needs a Ceres --solver (lm, dogleg, "
        "lbfgs, bfgs, ncg or steepest)");
  }
  if (flow.integrator == Integrator::kBackwardEuler &&
      flow.solver.residual == ResidualForm::kGradient) {
    throw UsageError(
        "--residual=gradient solves the static problem (minimize); "
        "backward-euler takes 'chord' or 'scalar'");
  }
  if (!(FLAGS_dt > 0)) throw UsageError("--dt must be > 0");
  if (FLAGS_inner_iterations <= 0)
    throw UsageError("--inner_iterations must be > 0");
  if (FLAGS_checkpoint_every <= 0) {
    throw UsageError("--checkpoint_every must be > 0");
  }
  if (!FLAGS_checkpoint.empty())
    CheckOutputPath("checkpoint", FLAGS_checkpoint);
  if (FLAGS_snapshot_every < 0)
    throw UsageError("--snapshot_every must be >= 0");
  flow.dt = FLAGS_dt;
  flow.adaptive_dt = FLAGS_adaptive_dt;
  flow.step_control = FLAGS_step_control;
  if (FLAGS_relax_iterations < 0)
    throw UsageError("--relax_iterations must be >= 0");
  flow.relax_iterations = FLAGS_relax_iterations;
  flow.inner_iterations = FLAGS_inner_iterations;
  if (!(FLAGS_metric_strength > 0))
    throw UsageError("--metric_strength must be > 0");
  flow.metric_strength = FLAGS_metric_strength;
  const StoppingRules rules = StoppingRulesFromFlags(FLAGS_steps);
  CheckOutputFlags();
  if (FLAGS_snapshot_every > 0) {
    struct stat info;
    if (FLAGS_snapshot_dir.empty() ||
        stat(FLAGS_snapshot_dir.c_str(), &info) != 0 ||
        !S_ISDIR(info.st_mode)) {
      throw UsageError("--snapshot_every needs an existing --snapshot_dir");
    }
  }
  MeshRepairReport repair;
  const TriangleMesh input = LoadInputMesh(&repair);
  const MeshTopology topology = BuildTopology(input);
  CheckFreeLoops(energy_options, topology.num_boundary_loops());
  const WillmoreEnergy energy(topology, energy_options);
  const std::vector<char> fixed =
      FixedVerticesFor(topology, energy_options, FLAGS_fixed_rings);
  if (std::count(fixed.begin(), fixed.end(), 0) == 0) {
    throw UsageError(FLAGS_input + ": no vertex is free to move");
  }
  // Area and volume constraints, resolved on the input (a resumed flow
  // holds the input's measures, not the checkpoint's).
  const SurfaceConstraints targets =
      ConstraintsFromFlags(input, energy_options);
  std::optional<ConstraintProjector> projector;
  if (!targets.empty()) {
    projector.emplace(input.triangles, fixed, targets);
    flow.constraints = &*projector;
  }
  TriangleMesh result = input;
  FlowState resumed;
  if (!FLAGS_resume.empty()) {
    ReadFlowCheckpoint(FLAGS_resume, input, &resumed, &result.positions);
    flow.resume = &resumed;
  }
  if (!FLAGS_checkpoint.empty()) {
    flow.checkpoint_every = FLAGS_checkpoint_every;
    flow.checkpoint = [&](const FlowState& state,
                          const Eigen::Matrix3Xd& positions) {
      WriteFlowCheckpoint(FLAGS_checkpoint, input, state, positions);
    };
  }
  flow.snapshot_every = FLAGS_snapshot_every;
  flow.snapshot = [&](int step, const Eigen::Matrix3Xd& positions) {
    TriangleMesh snapshot = input;
    snapshot.positions = positions;
    char name[64];
    std::snprintf(name, sizeof(name), "/step_%06d.%s", step,
                  FileExtension(FLAGS_output).c_str());
    WriteMesh(FLAGS_snapshot_dir + name, snapshot);
  };
  InstallInterruptHandlers();
  flow.relax_triangles = &input.triangles;
  const SolveSummary summary =
      Flow(energy, fixed, flow, rules, &result.positions);
  WriteResults(*FindCommand("flow"), input, topology, energy, result, summary);
  if (topology.is_closed() && topology.consistently_oriented) {
    const double before = EnclosedVolume(input.positions, input.triangles);
    const double after = EnclosedVolume(result.positions, input.triangles);
    LOG(INFO) << "enclosed volume " << before << " -> " << after << " ("
              << 100 * (after - before) / before << "%)";
  }
  return PrintOutcome(FLAGS_output, result, topology, energy, summary);
}

}  // namespace cli
}  // namespace willmore
