// Turns a PolygonSoup into a TriangleMesh the energy can trust, or refuses.
//
// The checks, in order, each naming the first offending element:
//   1. the soup has faces;
//   2. every coordinate is finite;
//   3. every face index is in range and no face repeats a vertex;
//   4. no triangle has a zero-length edge or zero area;
//   5. no two faces use the same vertices;
//   6. every edge has one or two faces;
//   7. the faces around every vertex form one fan (manifold vertices).
// Orientation is not a refusal: an orientable mesh whose faces disagree is
// re-oriented (in each connected component, the faces that disagree with
// the majority are flipped; MeshRepairReport::flipped_faces counts them),
// and a component that cannot be oriented (a Moebius strip, a Klein
// bottle) is kept with each face as it came (non_orientable_components):
// W needs no orientation, and what needs one (volume, normals, hole
// patches) refuses such a mesh itself.
// Polygons are triangulated as a fan from their first vertex:
// v0 v1 ... v(n-1) becomes (v0, v(i), v(i+1)) for i = 1 .. n-2, in the
// file's order.  The energy depends on this choice; triangulate beforehand
// if another one is wanted.  Vertices no face uses are dropped.
#ifndef WILLMORE_MESH_VALIDATION_H_
#define WILLMORE_MESH_VALIDATION_H_

#include <string>

#include "willmore/mesh.h"
#include "willmore/polygon_soup.h"

namespace willmore {

struct MeshRepairOptions {
  // Instead of refusing, drop the offending faces (faces with bad indices,
  // degenerate and duplicate faces, faces beyond the second at an edge,
  // smaller fans at non-manifold vertices) and keep the largest connected
  // component.
  bool repair = false;
};

// What a repair removed (all zero for a valid input), and what the
// orientation pass did (with or without repair).
struct MeshRepairReport {
  int faces_with_bad_vertices = 0;  // non-finite coordinates, bad indices
  int degenerate_faces = 0;         // repeated vertex, zero length or area
  int duplicate_faces = 0;
  int non_manifold_edge_faces = 0;
  // Faces flipped to agree with their component (with or without repair).
  int flipped_faces = 0;
  // Components that cannot be oriented, kept as they came.
  int non_orientable_components = 0;
  int non_manifold_vertex_faces = 0;
  int other_component_faces = 0;
  int unreferenced_vertices = 0;

  int removed_faces() const {
    return faces_with_bad_vertices + degenerate_faces + duplicate_faces +
           non_manifold_edge_faces + non_manifold_vertex_faces +
           other_component_faces;
  }
  // One line, e.g. "removed 12 faces (3 degenerate, 9 at non-manifold
  // edges), flipped 0, dropped 4 unreferenced vertices".
  std::string Summary() const;
};

// Throws InputError naming `path` and the first offending element unless
// options.repair is set.  `report` may be null.
TriangleMesh BuildTriangleMesh(const PolygonSoup& soup, const std::string& path,
                               const MeshRepairOptions& options = {},
                               MeshRepairReport* report = nullptr);
// The same, releasing the soup's polygons once they are triangulated (at a
// million vertices they take 64 MB, at the peak of loading); `soup` is
// left with its points and lines only.
TriangleMesh BuildTriangleMesh(PolygonSoup&& soup, const std::string& path,
                               const MeshRepairOptions& options = {},
                               MeshRepairReport* report = nullptr);

// Runs a mesh made in memory (a filled mesh, say) through the same checks
// as every input; throws InputError naming `name` and the first offending
// element.  Returns the mesh re-oriented as a file's would be (the same
// vertices in the same order: a mesh made in memory may not have unused
// ones).
TriangleMesh CheckTriangleMesh(const TriangleMesh& mesh,
                               const std::string& name,
                               MeshRepairReport* report = nullptr);

}  // namespace willmore

#endif  // WILLMORE_MESH_VALIDATION_H_
