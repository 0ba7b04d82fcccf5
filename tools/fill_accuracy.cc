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

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/polygon_soup.h"

DEFINE_string(original, "", "the mesh with holes");
DEFINE_string(truth, "", "the closed reference surface");
DEFINE_double(truth_sphere_radius, 0,
              "instead of --truth: the sphere of this radius around the "
              "origin");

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
      const willmore::DistanceStatistics s =
          sphere ? willmore::TriangleDistances(
                       filled, patch,
                       [](const Eigen::Vector3d& p) {
                         return std::abs(p.norm() - FLAGS_truth_sphere_radius);
                       })
                 : willmore::TriangleDistances(filled, patch, *distance);
      std::printf("| %s | %zu | %.3e | %.3e | %.4g, %.4g, %.4g |\n", argv[a],
                  patch.size(), s.mean / diagonal, s.max / diagonal,
                  s.farthest[0], s.farthest[1], s.farthest[2]);
    }
  } catch (const willmore::InputError& error) {
    std::fprintf(stderr, "fill_accuracy: %s\n", error.what());
    return 1;
  }
  return 0;
}
