#include "python_plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

#include "common_flags.h"
#include "willmore/atomic_file.h"

namespace willmore {
namespace cli {
namespace {

// Both scripts take their inputs on the command line; the PNG goes to a
// temporary name that the caller renames.
const char kPlotComparison[] = R"PY(
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
data = json.load(open(sys.argv[1]))
for key, xlabel, out in (("wall_time", "wall time (s)", sys.argv[2]),
                         ("iteration", "iteration", sys.argv[3])):
    fig, ax = plt.subplots(figsize=(8, 5), dpi=110)
    palette = plt.get_cmap("tab20").colors
    styles = ["-", "--", "-.", ":"]
    for index, run in enumerate(data["runs"]):
        trace = [r for r in run["trace"] if r["accepted"]]
        # Time on a log axis: the first record (t = 0) is drawn at 1 ms.
        xs = [max(r[key], 1e-3) if key == "wall_time" else r[key] for r in trace]
        ys = [max(r["W"], 1e-16) for r in trace]
        label = run["solver"] + ("" if run["residual"] == "-" else " / " + run["residual"])
        if run["termination"] not in ("CONVERGENCE", "TARGET_REACHED"):
            label += " (" + run["termination"] + ")"
        ax.plot(xs, ys, marker=".", markersize=3, linewidth=1.2, label=label,
                color=palette[(2 * index) % 20 + (index // 10) % 2],
                linestyle=styles[(index // 5) % 4])
    if data.get("target_W", -1) > 0:
        ax.axhline(data["target_W"], color="gray", linestyle="--", linewidth=0.8,
                   label="target W")
    ax.set_yscale("log")
    if key == "wall_time":
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("W (recomputed from the positions)")
    ax.set_title(data["input"] + ": %d vertices, W0 = %.6g" % (data["vertices"], data["initial_W"]))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, format="png")
)PY";

const char kRenderMesh[] = R"PY(
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib import cm, colors
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
import numpy as np

def read(path):
    with open(path) as f:
        nv, nf = map(int, f.readline().split())
        v = np.loadtxt(f, max_rows=nv, ndmin=2)
        t = np.loadtxt(f, max_rows=nf, dtype=int, ndmin=2)
    return v[:, :3], v[:, 3], t

meshes = [read(p) for p in sys.argv[4:]]
title, out, colouring = sys.argv[1], sys.argv[2], sys.argv[3]
grey = colouring == "grey"
values = np.concatenate([m[1] for m in meshes])
hi = max(np.percentile(values, 99), 1e-12)
norm = colors.Normalize(vmin=0, vmax=hi)
cmap = cm.viridis
# The camera: look along the direction of least spread, from above.
x0 = meshes[-1][0]
centre = x0.mean(axis=0)
_, _, vt = np.linalg.svd(x0 - centre, full_matrices=False)
view = vt[2] if vt[2][2] >= 0 else -vt[2]
elev = np.degrees(np.arcsin(np.clip(view[2], -1, 1))) * 0.5 + 20
azim = np.degrees(np.arctan2(view[1], view[0]))
light = np.array([0.3, 0.4, 1.0]); light /= np.linalg.norm(light)
fig = plt.figure(figsize=(6 * len(meshes) + 1, 6), dpi=110)
names = ["before", "after"] if len(meshes) == 2 else [""]
for k, (x, w, t) in enumerate(meshes):
    ax = fig.add_subplot(1, len(meshes), k + 1, projection="3d")
    tri = x[t]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    shade = 0.35 + 0.65 * np.abs(n @ light)
    if grey:
        rgb = np.repeat(0.85 * shade[:, None], 3, axis=1)
    else:
        rgb = cmap(norm(w[t].mean(axis=1)))[:, :3] * shade[:, None]
    ax.add_collection3d(Poly3DCollection(tri, facecolors=rgb, edgecolors="none"))
    lo, hi3 = x0.min(axis=0), x0.max(axis=0)
    half = (hi3 - lo).max() / 2
    for axis, c in zip("xyz", (lo + hi3) / 2):
        getattr(ax, "set_" + axis + "lim")(c - half, c + half)
    ax.view_init(elev=elev, azim=azim)
    ax.set_box_aspect((1, 1, 1), zoom=1.4)
    ax.set_axis_off()
    ax.set_title(names[k])
mappable = cm.ScalarMappable(norm=norm, cmap=cmap)
fig.subplots_adjust(left=0, right=0.92, bottom=0, top=0.9, wspace=0)
if not grey:
    fig.colorbar(mappable, ax=fig.axes, shrink=0.6, label="W_v")
fig.suptitle(title)
fig.savefig(out, format="png")
)PY";

// The interpreter: $WILLMORE_PYTHON if set (tests point it at one without
// matplotlib), else Debian's, where python3-matplotlib lives, even when
// another python3 comes first on PATH, else python3 on PATH.
std::string Python() {
  const char* chosen = std::getenv("WILLMORE_PYTHON");
  if (chosen != nullptr && *chosen != 0) return chosen;
  return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

// Runs `arguments` (the program first, looked up on PATH) with no shell in
// between, standard output discarded and standard error into `log` (or
// discarded when empty); returns its exit status, -1 if it could not start
// or did not exit.
int Run(const std::vector<std::string>& arguments, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& argument : arguments)
    argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null",
                                   O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO,
                                   log.empty() ? "/dev/null" : log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid;
  const int spawned =
      posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The last lines of a log, joined into one line for an error message.
std::string LogTail(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string tail;
  for (size_t k = lines.size() > 3 ? lines.size() - 3 : 0; k < lines.size();
       ++k) {
    tail += (tail.empty() ? "" : " | ") + lines[k];
  }
  return tail.size() > 300 ? tail.substr(tail.size() - 300) : tail;
}

// Runs the interpreter on `script` with `arguments`, the script and the
// interpreter's log in a private temporary folder; throws on failure with
// the end of that log in the message.
void RunPython(const char* script, const std::vector<std::string>& arguments,
               const std::string& what) {
  char folder[] = "/tmp/willmore-plot-XXXXXX";
  if (mkdtemp(folder) == nullptr)
    throw std::runtime_error(what + ": cannot create a temporary folder");
  const std::string script_path = std::string(folder) + "/plot.py";
  const std::string log_path = std::string(folder) + "/python.log";
  bool written;
  {
    std::ofstream out(script_path);
    out << script;
    written = static_cast<bool>(out);
  }
  std::vector<std::string> command = {Python(), script_path};
  command.insert(command.end(), arguments.begin(), arguments.end());
  const int status = written ? Run(command, log_path) : -1;
  const std::string tail = LogTail(log_path);
  unlink(script_path.c_str());
  unlink(log_path.c_str());
  rmdir(folder);
  if (status != 0) {
    throw std::runtime_error(what + ": matplotlib failed" +
                             (tail.empty() ? std::string() : ": " + tail));
  }
}

// Vertices with their value, then triangles, as plain text for the script.
std::string WriteMeshForPlot(const TriangleMesh& mesh,
                             const std::vector<double>& values) {
  char path[] = "/tmp/willmore-mesh-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file");
  close(fd);
  std::ofstream out(path);
  out.precision(9);
  out << mesh.num_vertices() << " " << mesh.num_triangles() << "\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    out << mesh.positions(0, v) << " " << mesh.positions(1, v) << " "
        << mesh.positions(2, v) << " " << values[v] << "\n";
  }
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    out << mesh.triangles(0, t) << " " << mesh.triangles(1, t) << " "
        << mesh.triangles(2, t) << "\n";
  }
  return path;
}

}  // namespace

void CheckMatplotlib(const std::string& flag) {
  if (Run({Python(), "-c", "import matplotlib, numpy"}, "") != 0) {
    throw UsageError(flag +
                     " needs python3 with matplotlib (Debian: apt-get install "
                     "python3-matplotlib; tools/setup.sh installs it)");
  }
}

void PlotComparison(const std::string& out_dir) {
  const std::string time_png = out_dir + "/compare.png";
  const std::string iteration_png = out_dir + "/iterations.png";
  RunPython(
      kPlotComparison,
      {out_dir + "/compare.json", time_png + ".tmp", iteration_png + ".tmp"},
      time_png);
  std::rename((time_png + ".tmp").c_str(), time_png.c_str());
  std::rename((iteration_png + ".tmp").c_str(), iteration_png.c_str());
}

void RenderMesh(const TriangleMesh& mesh, const std::vector<double>& values,
                const TriangleMesh* before,
                const std::vector<double>* before_values,
                const std::string& title, const std::string& png,
                MeshColouring colouring) {
  std::vector<std::string> files;
  if (before) files.push_back(WriteMeshForPlot(*before, *before_values));
  files.push_back(WriteMeshForPlot(mesh, values));
  std::vector<std::string> arguments = {
      title, png + ".tmp",
      colouring == MeshColouring::kGrey ? "grey" : "energy"};
  arguments.insert(arguments.end(), files.begin(), files.end());
  try {
    RunPython(kRenderMesh, arguments, png);
  } catch (...) {
    for (const std::string& file : files) unlink(file.c_str());
    throw;
  }
  for (const std::string& file : files) unlink(file.c_str());
  if (std::rename((png + ".tmp").c_str(), png.c_str()) != 0)
    throw std::runtime_error(png + ": cannot write");
}

}  // namespace cli
}  // namespace willmore
