// How close filled holes come to the true surface.
//
//   build/tools/fill_accuracy --original=HOLES.off --truth=TRUE.off
//                             FILLED_1.off [FILLED_2.off ...]
//
// For each filled mesh: its patches are the triangles the original lacks
// (compared by corner positions, so any hole filler's output works); the
// corners and centroids of those triangles are measured against the true
// surface.  Prints one table row per filled mesh: patch triangles, mean and
// maximum distance as fractions of the true mesh's bounding-box diagonal.
#include <gflags/gflags.h>

#include <cstdio>
#include <string>

#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/polygon_soup.h"

DEFINE_string(original, "", "the mesh with holes");
DEFINE_string(truth, "", "the closed reference surface");

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "fill_accuracy --original=HOLES --truth=TRUTH FILLED...");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_original.empty() || FLAGS_truth.empty() || argc < 2) {
    std::fprintf(stderr,
                 "fill_accuracy: needs --original, --truth and at "
                 "least one filled mesh\n");
    return 1;
  }
  try {
    const willmore::TriangleMesh original = willmore::ReadMesh(FLAGS_original);
    const willmore::TriangleMesh truth = willmore::ReadMesh(FLAGS_truth);
    const willmore::SurfaceDistance distance(truth);
    const double diagonal = willmore::BoundingBoxDiagonal(truth.positions);
    std::printf(
        "| filled mesh | patch triangles | mean / diagonal | max / "
        "diagonal | farthest point |\n|---|---|---|---|---|\n");
    for (int a = 1; a < argc; ++a) {
      const willmore::TriangleMesh filled = willmore::ReadMesh(argv[a]);
      const std::vector<int> patch = willmore::AddedTriangles(filled, original);
      const willmore::DistanceStatistics s =
          willmore::TriangleDistances(filled, patch, distance);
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
