// How close filled holes come to the true surface.
//
//   build/tools/fill_accuracy --original=HOLES.off
//       (--truth=TRUE.off | --truth_sphere_radius=R) FILLED.off [...]
//
// For each filled mesh: its patches are the triangles the original lacks
// (compared by corner positions, so any hole filler's output works); the
// corners and centroids of those triangles are measured against the true
// surface.  Prints one table row per filled mesh: patch triangles, mean and
// maximum distance as fractions of the true mesh's bounding-box diagonal.
#include <gflags/gflags.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <string>

#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/polygon_soup.h"

DEFINE_string(original, "", "the mesh with holes");
DEFINE_string(truth, "", "the closed reference surface");
DEFINE_int32(worst_patches, 0,
             "also list this many of each mesh's patches (connected sets of "
             "added triangles) with the largest share of the summed "
             "distance");
DEFINE_double(truth_sphere_radius, 0,
              "instead of --truth: the sphere of this radius around the "
              "origin");

namespace {

// The patches (sets of added triangles joined by shared corners) with the
// largest share of the summed distance, one line each.
void PrintWorstPatches(
    const willmore::TriangleMesh& filled, const std::vector<int>& added,
    const willmore::DistanceStatistics& all, double diagonal,
    const std::function<double(const Eigen::Vector3d&)>& reference) {
  std::vector<int> parent(filled.num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int v) {
    return parent[v] == v ? v : parent[v] = root(parent[v]);
  };
  for (int t : added) {
    for (int s = 1; s < 3; ++s)
      parent[root(filled.triangles(s, t))] = root(filled.triangles(0, t));
  }
  std::map<int, std::vector<int>> patches;
  for (int t : added) patches[root(filled.triangles(0, t))].push_back(t);
  struct Row {
    double share;
    int triangles;
    willmore::DistanceStatistics s;
  };
  std::vector<Row> rows;
  const double total = all.mean * all.samples;
  for (const auto& [key, triangles] : patches) {
    const willmore::DistanceStatistics s =
        willmore::TriangleDistances(filled, triangles, reference);
    rows.push_back({total > 0 ? s.mean * s.samples / total : 0,
                    static_cast<int>(triangles.size()), s});
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return a.share > b.share; });
  for (int i = 0; i < FLAGS_worst_patches && i < static_cast<int>(rows.size());
       ++i) {
    const Row& r = rows[i];
    std::printf(
        "    patch of %d triangles: %.1f%% of the sum, mean %.3e, max "
        "%.3e, at %.4g, %.4g, %.4g\n",
        r.triangles, 100 * r.share, r.s.mean / diagonal, r.s.max / diagonal,
        r.s.farthest[0], r.s.farthest[1], r.s.farthest[2]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "fill_accuracy --original=HOLES --truth=TRUTH FILLED...");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  const bool sphere = FLAGS_truth_sphere_radius > 0;
  if (FLAGS_original.empty() || FLAGS_truth.empty() == !sphere || argc < 2) {
    std::fprintf(stderr,
                 "fill_accuracy: needs --original, one of --truth and "
                 "--truth_sphere_radius, and at least one filled mesh\n");
    return 1;
  }
  try {
    const willmore::TriangleMesh original = willmore::ReadMesh(FLAGS_original);
    // The sphere is measured against its own distance function.
    willmore::TriangleMesh truth;
    if (!sphere) truth = willmore::ReadMesh(FLAGS_truth);
    std::unique_ptr<willmore::SurfaceDistance> distance;
    if (!sphere) distance = std::make_unique<willmore::SurfaceDistance>(truth);
    const double diagonal =
        sphere ? 2 * std::sqrt(3.0) * FLAGS_truth_sphere_radius
               : willmore::BoundingBoxDiagonal(truth.positions);
    std::printf(
        "| filled mesh | patch triangles | mean / diagonal | max / "
        "diagonal | farthest point |\n|---|---|---|---|---|\n");
    for (int a = 1; a < argc; ++a) {
      const willmore::TriangleMesh filled = willmore::ReadMesh(argv[a]);
      const std::vector<int> patch = willmore::AddedTriangles(filled, original);
      const std::function<double(const Eigen::Vector3d&)> reference =
          [&](const Eigen::Vector3d& p) {
            return sphere ? std::abs(p.norm() - FLAGS_truth_sphere_radius)
                          : (*distance)(p);
          };
      const willmore::DistanceStatistics s =
          willmore::TriangleDistances(filled, patch, reference);
      std::printf("| %s | %zu | %.3e | %.3e | %.4g, %.4g, %.4g |\n", argv[a],
                  patch.size(), s.mean / diagonal, s.max / diagonal,
                  s.farthest[0], s.farthest[1], s.farthest[2]);
      if (FLAGS_worst_patches > 0)
        PrintWorstPatches(filled, patch, s, diagonal, reference);
    }
  } catch (const willmore::InputError& error) {
    std::fprintf(stderr, "fill_accuracy: %s\n", error.what());
    return 1;
  }
  return 0;
}
