#include "command_registry.h"

#include <gflags/gflags.h>

#include <algorithm>
#include <sstream>

#include "command_flags.h"
#include "common_flags.h"

namespace willmore {
namespace cli {

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      {"energy", kEnergyCommand,
       "print the discrete Willmore energy of a mesh as JSON",
       "willmore energy --input=FILE [--boundary=fixed|free] "
       "[--per_vertex=OUT.ply]",
       "Prints one JSON object on stdout: input, vertices, faces, "
       "interior_edges,\n"
       "boundary_edges, boundary_loops, boundary (none|fixed|free), W, "
       "W_bobenko\n"
       "(= W/2), min_beta and cocircular_edges (diamonds with |sin beta| "
       "below\n"
       "--singular_sin).  With --per_vertex, also writes the mesh as PLY with "
       "the\n"
       "per-vertex energy W_v as the 'quality' property and the discrete "
       "Gauss\n"
       "curvature as 'gauss_curvature'.",
       &RunEnergyCommand},
      {"minimize", kMinimizeCommand,
       "compute a Willmore surface: minimise W with any solver",
       "willmore minimize --input=F --output=G [--solver=NAME] "
       "[--residual=chord|scalar]\n"
       "       [--boundary=fixed|free] [--max_iterations=N] [--report=R.json] "
       "[--trace=T.csv]",
       "Minimises W over the free vertices and writes the result.  Solvers: "
       "the paper's\n"
       "semi-implicit scheme flowing to a steady state, Ceres trust region\n"
       "(lm, dogleg), Ceres line search (lbfgs, bfgs, ncg, steepest) and "
       "Ceres'\n"
       "GradientProblemSolver (gradient-lbfgs, gradient-ncg).  The default, "
       "auto, takes\n"
       "preconditioned-lbfgs for closed meshes without cocircular diamonds "
       "and "
       "dogleg otherwise.\n"
       "With a fixed boundary the\n"
       "loops and --fixed_rings rings next to them are held (G1).  A closed "
       "mesh with\n"
       "nothing held keeps the energy's Moebius null space: nothing is pinned. "
       " Prints the\n"
       "result's energy keys; progress goes to stderr.  SIGINT or SIGTERM "
       "stops at the\n"
       "next iteration, writes the best state with termination INTERRUPTED, "
       "exit 130.",
       &RunMinimizeCommand},
      {"flow", kFlowCommand, "run discrete Willmore flow in time",
       "willmore flow --input=F --output=G "
       "--integrator=backward-euler|semi-implicit|forward-euler\n"
       "       --dt=DT --steps=N [--adaptive_dt] [--solver=NAME] "
       "[--snapshot_every=K --snapshot_dir=D]",
       "Backward Euler minimises W(x) + |x - x_t|^2 / (2 dt) per step with a "
       "Ceres solver\n"
       "(--solver, default lm) on one reused Problem; semi-implicit solves\n"
       "(I/dt + K) dx = -grad W; forward Euler steps along -grad W.  "
       "--adaptive_dt doubles\n"
       "dt after a step that lowers W and rejects and quarters it otherwise.",
       &RunFlowCommand},
      {"restore", kRestoreCommand,
       "restore a marked region from its surroundings (G1), on the prior "
       "that rebuilds known patches nearby best",
       "willmore restore --input=F --output=G (--free_vertices=FILE | "
       "--free_faces=FILE |\n"
       "       --free_sphere=x,y,z,r | --free_property=NAME) [minimize's "
       "flags]",
       "Holds every vertex outside the selection fixed and rebuilds the "
       "selection from them,\n"
       "so that the fixed surroundings give position and tangent data (G1) "
       "wherever a ring\n"
       "of fixed vertices encloses the region; islands of fixed vertices "
       "inside it are\n"
       "allowed.  Index files use the mesh file's 0-based numbers, one a "
       "line.  The region\n"
       "starts from its bi-Laplacian fair (--restore_start: cotan, as CGAL's "
       "fair, or uniform),\n"
       "then Willmore flows for the time (--restore_scale h)^2 with each free "
       "vertex moving\n"
       "along its normal (--restore_rounds steps, the normals recomputed), so "
       "the triangles\n"
       "stay sound; inf minimises W along the normals (the Willmore patch), 0 "
       "keeps the fair.\n"
       "By default (--restore_choice) the start and the scale are chosen on "
       "data: known\n"
       "patches of the region's size nearby are restored by each candidate, "
       "and the one\n"
       "that rebuilds them closest is used (stderr and the report name it).  "
       "--along_normals=false\n"
       "minimises W over free positions with --solver instead.  Either way "
       "only the region\n"
       "the free vertices touch is solved.",
       &RunRestoreCommand},
      {"denoise", kDenoiseCommand,
       "remove noise by Willmore flow along the normals, volume held",
       "willmore denoise --input=F --output=G [--noise=auto|S] [--scale=S] "
       "[--boundary=fixed|free]\n"
       "       [--free_vertices=FILE | --free_faces=FILE | "
       "--free_sphere=x,y,z,r | --free_property=NAME]",
       "Backward-Euler steps of Willmore flow, each vertex moving in its "
       "normal's frame,\n"
       "min W(x) + |x - x_t|^2_P / (2 tau) (tangential moves "
       "--tangential_stiffness times dearer),\n"
       "with the step doubling from tau = (0.3 h)^2\n"
       "(h the median edge), until the surface has moved as far (RMS) as the "
       "noise\n"
       "estimated in it (--noise to give it in edge lengths; --scale=S for a "
       "fixed\n"
       "time (S h)^2 instead).  The result does not depend on the mesh's "
       "size.  A closed\n"
       "mesh with nothing held is rescaled to its input's volume; open ones "
       "hold their\n"
       "loops and --fixed_rings rings; a selection flag denoises only "
       "there.  The report\n"
       "adds the noise, the distance moved, the flow time and the volumes.  "
       "Each step runs\n"
       "at most 50 LBFGS iterations (--max_iterations): 15 is about 2.5 "
       "times as fast on\n"
       "a large mesh, and 3% farther from the truth on tools/denoise_benchmark "
       "(docs/restoration.md).",
       &RunDenoiseCommand},
      {"fill", kFillCommand,
       "fill holes: triangulate, refine, and Willmore-fair with G1",
       "willmore fill --input=F --output=G [--holes=all|LIST] "
       "[--max_hole_edges=N] [minimize's flags]",
       "For each chosen boundary loop: a minimum-weight triangulation "
       "(Liepa 2003: the\n"
       "largest dihedral angle, then the area), refinement to the edge "
       "density around the\n"
       "hole with Delaunay edge swaps, a bi-Laplace start, then the "
       "minimisation of W over\n"
       "the new vertices with everything else held (G1 to the surroundings). "
       " The log and\n"
       "the report list each hole's loop number, length and new vertices.  "
       "With --holes=all the\n"
       "outer border of an open surface (the longest loop, holding most "
       "boundary edges and\n"
       "spanning at least --border_area of its area) stays open; the log "
       "and the report's\n"
       "border_loop name it.",
       &RunFillCommand},
      {"compare", kCompareCommand,
       "run many solvers from the same start, side by side",
       "willmore compare --input=F --out_dir=D [--solvers=LIST] "
       "[--residuals=chord,scalar,gradient]\n"
       "       [--max_time=S] [--max_iterations=N] [--target_W=X] [boundary "
       "and selection flags]",
       "Runs every requested solver (and, for the Ceres ones and backward "
       "Euler, every\n"
       "residual form) from the same positions with the same stopping rules, "
       "and writes\n"
       "D/compare.json (every run's trace), D/compare.md (one table row per "
       "run), and\n"
       "D/compare.png and D/iterations.png (W on a log scale against time and "
       "iteration;\n"
       "matplotlib).  W is recomputed from the positions.  A run that fails "
       "keeps its best\n"
       "iterate and its message.  Without a selection flag, the boundary is "
       "held as in\n"
       "minimize (--boundary, --fixed_rings); with one, everything outside it "
       "is.",
       &RunCompareCommand},
  };
  return commands;
}

const Command* FindCommand(const std::string& name) {
  for (const Command& command : Commands()) {
    if (command.name == name) return &command;
  }
  return nullptr;
}

std::string ProgramHelp() {
  std::ostringstream out;
  out << "willmore: the discrete Willmore energy (Bobenko and Schroeder 2005) "
         "of\n"
         "triangle meshes, Willmore flow and Willmore surfaces.\n\n"
         "usage: willmore COMMAND [--flag=value ...] [--flagfile=FILE]\n\n"
         "commands:\n";
  for (const Command& command : Commands()) {
    out << "  " << command.name
        << std::string(12 - std::min<size_t>(11, command.name.size()), ' ')
        << command.summary << "\n";
  }
  out << "\n`willmore COMMAND --help` describes a command and its flags.\n";
  return out.str();
}

std::vector<std::string> FlagsOf(const Command& command) {
  // The command's own flags first, then those it shares, each in
  // alphabetical order.
  std::vector<std::pair<bool, std::string>> keyed;
  for (const FlagUse& use : FlagUses()) {
    if (use.commands & command.bit)
      keyed.emplace_back(use.commands != command.bit, use.name);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::string> names;
  for (const auto& [shared, name] : keyed) names.push_back(name);
  return names;
}

namespace {

// `text` wrapped to lines of at most `width` characters after `indent`.
std::string Wrapped(const std::string& text, const std::string& indent,
                    size_t width) {
  std::istringstream words(text);
  std::string line, out, word;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

// gflags prints a double's default at full precision (0.4 as
// 0.40000000000000002); 15 digits give what a user would type, where they
// read back the same.
std::string ShownDefault(const gflags::CommandLineFlagInfo& info) {
  if (info.type != "double") return info.default_value;
  const double value = std::stod(info.default_value);
  std::ostringstream shown;
  shown.precision(15);
  shown << value;
  return std::stod(shown.str()) == value ? shown.str() : info.default_value;
}

}  // namespace

std::string CommandHelp(const Command& command) {
  std::ostringstream out;
  out << "usage: " << command.usage << "\n\n"
      << command.description << "\n\nflags:\n";
  bool shared_heading = false;
  for (const std::string& name : FlagsOf(command)) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) continue;
    if (!shared_heading && FindFlagUse(name)->commands != command.bit) {
      out << "\nshared with other commands:\n";
      shared_heading = true;
    }
    out << "  --" << name << " (" << info.type << ", default '"
        << ShownDefault(info) << "')\n"
        << Wrapped(info.description, "      ", 72);
  }
  out << "  --flagfile=FILE\n      Read flags from FILE, one --flag=value a "
         "line.\n";
  return out.str();
}

void CheckFlagsApply(const Command& command) {
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  for (const gflags::CommandLineFlagInfo& info : all) {
    if (info.is_default) continue;
    const FlagUse* use = FindFlagUse(info.name);
    if (use == nullptr || (use->commands & command.bit)) continue;
    throw UsageError("--" + info.name + " does not apply to 'willmore " +
                     command.name + "' (see willmore " + command.name +
                     " --help)");
  }
}

}  // namespace cli
}  // namespace willmore
