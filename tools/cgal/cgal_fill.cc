// CGAL's hole filling, for the side-by-side comparison with `willmore fill`
// (tools/compare_fill_cgal.sh).
//
//   cgal_fill INPUT.off OUTPUT.off
//
// Fills every boundary loop with
// CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole at its
// defaults (Liepa's triangulation and refinement, then bi-Laplacian fairing
// with tangent continuity, fairing_continuity = 1), and prints the holes
// filled, the faces added and the time on stdout.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: cgal_fill INPUT.off OUTPUT.off\n");
    return 1;
  }
  Mesh mesh;
  std::ifstream in(argv[1]);
  if (!in || !(in >> mesh) || mesh.is_empty()) {
    std::fprintf(stderr, "cgal_fill: %s: cannot read the mesh\n", argv[1]);
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<Mesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
  int filled = 0, faces = 0, failed = 0;
  for (Mesh::Halfedge_index h : holes) {
    std::vector<Mesh::Face_index> patch_faces;
    std::vector<Mesh::Vertex_index> patch_vertices;
    const bool ok = std::get<0>(PMP::triangulate_refine_and_fair_hole(
        mesh, h, std::back_inserter(patch_faces),
        std::back_inserter(patch_vertices)));
    ok ? ++filled : ++failed;
    faces += static_cast<int>(patch_faces.size());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  std::ofstream out(argv[2]);
  out.precision(17);
  if (!(out << mesh)) {
    std::fprintf(stderr, "cgal_fill: %s: cannot write\n", argv[2]);
    return 1;
  }
  std::printf("holes %zu filled %d failed %d faces_added %d time %.4f\n",
              holes.size(), filled, failed, faces, seconds);
  return 0;
}
