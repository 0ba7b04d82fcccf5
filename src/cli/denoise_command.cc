// willmore denoise: Willmore flow along the normals for as long as the noise
// it estimates (willmore/denoise.h), the volume held.
#include <glog/logging.h>

#include <algorithm>
#include <cmath>

#include "command_registry.h"
#include "common_flags.h"
#include "constraint_flags.h"
#include "selection_flags.h"
#include "solve_flags.h"
#include "willmore/denoise.h"
#include "willmore/mesh_io.h"
#include "willmore/solve_region.h"
#include "willmore/topology.h"

WILLMORE_FLAG(double, scale, 0, kDenoiseCommand,
              "0 flows until the surface has moved as far as the "
              "noise (--noise, or estimated); S > 0 flows for the fixed time "
              "(S h)^2, h the median edge length, in --time_steps steps.");
WILLMORE_FLAG(double, noise, 0, kDenoiseCommand,
              "The noise's standard deviation along the normals, in "
              "median edge lengths; 0 estimates it from the mesh.");
WILLMORE_FLAG(double, discrepancy, 1, kDenoiseCommand,
              "Stop when the RMS distance moved is this many times "
              "the noise.");
WILLMORE_FLAG(int32, time_steps, 2, kDenoiseCommand,
              "With --scale > 0: the number of backward-Euler steps.");
WILLMORE_FLAG(double, tangential_stiffness, 10, kDenoiseCommand,
              "How much more a tangential move costs than a normal "
              "one (inf: along the normals only; 1: isotropic).  W sees "
              "circles, not lengths: weakly held vertices slide and "
              "triangles degenerate.");

WILLMORE_FLAG(bool, flip_edges, true, kDenoiseCommand,
              "Flow on the triangles with the edges flipped that are plainly "
              "not Delaunay (the output keeps the input's): W on a mesh is "
              "mostly its triangulation's, which the flow would otherwise "
              "lower by moving vertices off the surface.");
WILLMORE_FLAG(double, flip_tolerance, 0.3, kDenoiseCommand,
              "With --flip_edges: flip an edge whose opposite angles add up "
              "to more than pi plus this many radians.");
WILLMORE_FLAG(int32, relax_input, 0, kDenoiseCommand,
              "Steps of tangential relaxation of the input first (each free "
              "vertex toward its neighbours' centroid in its tangent plane; "
              "the volume stays the input's), for noise with a part across "
              "the normals (a scanner's along its rays): at isotropic noise "
              "3 brought the benchmark's tori 31-33% closer to the truth, "
              "but with noise along the normals alone the torus 50% "
              "farther.");

namespace willmore {
namespace cli {

int RunDenoiseCommand() {
  EnergyOptions energy_options = EnergyOptionsFromFlags();
  energy_options.num_threads = FLAGS_num_threads;
  DenoiseOptions options;
  options.scale = FLAGS_scale;
  options.noise = FLAGS_noise;
  options.discrepancy = FLAGS_discrepancy;
  options.steps = FLAGS_time_steps;
  options.tangential_stiffness = FLAGS_tangential_stiffness;
  options.flip_edges = FLAGS_flip_edges;
  options.flip_tolerance = FLAGS_flip_tolerance;
  options.input_relaxation_steps = FLAGS_relax_input;
  // On unless turned off (the flag's default, false, is minimize's and
  // flow's).
  options.keep_volume = !WILLMORE_FLAG_GIVEN(keep_volume) || FLAGS_keep_volume;
  if (WILLMORE_FLAG_GIVEN(max_iterations))
    options.max_iterations = FLAGS_max_iterations;
  if (!(FLAGS_scale >= 0) || !std::isfinite(FLAGS_scale))
    throw UsageError("--scale must be a number >= 0 (0: from the noise)");
  if (!(FLAGS_noise >= 0) || !std::isfinite(FLAGS_noise))
    throw UsageError("--noise must be a number >= 0 (0: estimated)");
  if (!(FLAGS_discrepancy > 0) || !std::isfinite(FLAGS_discrepancy))
    throw UsageError("--discrepancy must be > 0");
  if (FLAGS_time_steps <= 0) throw UsageError("--time_steps must be > 0");
  if (!(FLAGS_tangential_stiffness > 0))
    throw UsageError("--tangential_stiffness must be > 0 (inf: normals only)");
  if (FLAGS_max_iterations <= 0)
    throw UsageError("--max_iterations must be > 0");
  if (!(FLAGS_flip_tolerance >= 0) || !std::isfinite(FLAGS_flip_tolerance))
    throw UsageError("--flip_tolerance must be a number of radians >= 0");
  if (FLAGS_relax_input < 0) throw UsageError("--relax_input must be >= 0");
  std::string why;
  if (!ValidateDenoiseOptions(options, &why)) throw UsageError(why);
  CheckSelectionFlags();
  const StoppingRules rules = StoppingRulesFromFlags(options.max_iterations);
  CheckOutputFlags();
  MeshRepairReport repair;
  const TriangleMesh input = LoadInputMesh(&repair);
  const MeshTopology topology = BuildTopology(input);
  RequireOrientation(topology, "denoise (it moves vertices along normals)");
  CheckFreeLoops(energy_options, topology.num_boundary_loops());
  const WillmoreEnergy energy(topology, energy_options);
  const std::vector<char> fixed =
      FixedVerticesFromFlags(input, topology, energy_options);
  if (std::count(fixed.begin(), fixed.end(), 0) == 0) {
    throw UsageError(FLAGS_input + ": no vertex is free to move");
  }
  InstallInterruptHandlers();
  TriangleMesh result = input;
  const DenoiseSummary summary = DenoiseOverFreeRegion(
      input, energy, energy_options, fixed, options, rules, &result.positions);
  LOG(INFO) << "denoise: noise " << summary.noise << " ("
            << summary.noise / summary.median_edge << " h), moved "
            << summary.moved << ", flow time " << summary.tau << " ("
            << summary.tau / (summary.median_edge * summary.median_edge)
            << " h^2) in " << summary.solves << " steps, on the triangles with "
            << summary.flipped_edges << " edges flipped";
  if (summary.relaxed_tangentially) {
    LOG(INFO) << "the flow thinned a triangle below half the input's "
                 "smallest angle; the result was relaxed tangentially";
  }
  if (topology.is_closed()) {
    LOG(INFO) << "enclosed volume " << summary.volume_before << " -> "
              << summary.volume_after << " ("
              << 100 * (summary.volume_after - summary.volume_before) /
                     summary.volume_before
              << "%)" << (summary.volume_rescaled ? ", rescaled" : "");
  }
  WriteResults(
      *FindCommand("denoise"), input, topology, energy, result, topology,
      energy, summary.solve, [&](JsonWriter* json) {
        json->Key("denoise").BeginObject();
        json->Key("median_edge").Number(summary.median_edge);
        json->Key("noise").Number(summary.noise);
        json->Key("moved").Number(summary.moved);
        json->Key("flow_time").Number(summary.tau);
        json->Key("steps").Integer(summary.solves);
        json->Key("flipped_edges").Integer(summary.flipped_edges);
        json->Key("relaxed_tangentially").Bool(summary.relaxed_tangentially);
        if (topology.is_closed()) {
          json->Key("volume_before").Number(summary.volume_before);
          json->Key("volume_after").Number(summary.volume_after);
          json->Key("volume_rescaled").Bool(summary.volume_rescaled);
        }
        json->EndObject();
      });
  return PrintOutcome(FLAGS_output, result, topology, energy, summary.solve);
}

}  // namespace cli
}  // namespace willmore
