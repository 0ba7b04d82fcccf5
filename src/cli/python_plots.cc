#include "python_plots.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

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

// Debian's interpreter, where python3-matplotlib lives, even when another
// python3 comes first on PATH.
std::string Python() {
  return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

// Runs python3 on `script` with `arguments`; throws on failure.
void RunPython(const char* script, const std::string& arguments,
               const std::string& what) {
  char script_path[] = "/tmp/willmore-plot-XXXXXX";
  const int fd = mkstemp(script_path);
  if (fd < 0)
    throw std::runtime_error(what + ": cannot create a temporary file");
  const std::string text = script;
  const bool written =
      write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  const std::string command = Python() + " " + std::string(script_path) + " " +
                              arguments + " 2>/tmp/willmore-plot.log";
  const int status = written ? std::system(command.c_str()) : -1;
  unlink(script_path);
  if (status != 0) {
    throw std::runtime_error(
        what + ": matplotlib failed (see /tmp/willmore-plot.log)");
  }
}

std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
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
  const std::string probe =
      Python() + " -c 'import matplotlib, numpy' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) {
    throw UsageError(flag +
                     " needs python3 with matplotlib (Debian: apt-get install "
                     "python3-matplotlib; tools/setup.sh installs it)");
  }
}

void PlotComparison(const std::string& out_dir) {
  const std::string time_png = out_dir + "/compare.png";
  const std::string iteration_png = out_dir + "/iterations.png";
  RunPython(kPlotComparison,
            Quote(out_dir + "/compare.json") + " " + Quote(time_png + ".tmp") +
                " " + Quote(iteration_png + ".tmp"),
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
  std::string arguments =
      Quote(title) + " " + Quote(png + ".tmp") + " " +
      (colouring == MeshColouring::kGrey ? "grey" : "energy");
  for (const std::string& file : files) arguments += " " + Quote(file);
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
