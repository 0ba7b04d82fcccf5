// Hole filling in three stages, each a free function over a TriangleMesh:
//
//   1. TriangulateHole: a minimum-weight triangulation of a boundary loop in
//      the manner of Liepa ("Filling holes in meshes", SGP 2003, Section
//      3.1): among all triangulations that use only the loop's vertices, the
//      one that minimises first the largest dihedral angle (between patch
//      triangles, and between the patch and the mesh across the loop), then
//      the total area.  Dynamic programming over the loop's chords, O(n^3).
//   2. RefineHolePatch: Liepa's refinement (Section 3.2): split a patch
//      triangle at its centroid while the centroid lies farther than
//      sigma / sqrt(2) from each corner, where sigma is the local edge length
//      (inherited from the edges around the hole), and relax the interior
//      patch edges towards a Delaunay triangulation by edge swaps.  The patch
//      then has the edge density of the surface around it.
//   3. InitialFairing: the free vertices solve the uniform bi-Laplace
//      equation (least squares on the umbrella operator) with everything else
//      held, a smooth starting point for the Willmore fairing that follows
//      (minimizer.h, with every vertex outside the patches fixed: the loop
//      and the ring around it give position and tangent data, G1).
#ifndef WILLMORE_HOLE_FILLING_H_
#define WILLMORE_HOLE_FILLING_H_

#include <Eigen/Core>
#include <array>
#include <vector>

#include "willmore/mesh.h"
#include "willmore/topology.h"

namespace willmore {

// What filling one boundary loop added.
struct HolePatch {
  int loop = -1;           // index into MeshTopology::boundary_loops
  int boundary_edges = 0;  // the loop's length
  int first_triangle = 0;  // the patch is triangles [first, first + count)
  int num_triangles = 0;
  std::vector<int> new_vertices;
  double largest_dihedral = 0;  // of the triangulation, radians
  // (copy, kept): where the loop passed twice through one point (a hole cut
  // through a vertex leaves two copies of it), the copy was welded to the
  // kept vertex, so that the filled surface has one vertex there, as before
  // the cut.
  std::vector<std::array<int, 2>> welded;
};

// The triangles (counter-clockwise, consistent with the mesh) of a
// minimum-weight triangulation of `topology.boundary_loops[loop]`.  Chords
// that are already mesh edges are never used; a hole that cannot be
// triangulated without one throws std::runtime_error.
std::vector<std::array<int, 3>> TriangulateHole(const TriangleMesh& mesh,
                                                const MeshTopology& topology,
                                                int loop,
                                                double* largest_dihedral);

// TriangulateHole's triangles for each listed loop, appended to `mesh` (no
// new vertices); returns one HolePatch per loop.  A loop that passes twice
// through one point is triangulated with the two copies welded into one
// vertex, where that gives a manifold: the loop splits there into cycles,
// each triangulated on its own (without the weld, no chord may join the
// copies, and the patch folds over the pinch).  The mesh's triangles at a
// welded copy are moved to the kept vertex, leaving the copy unused until
// RemoveWeldedCopies.  With `weld_pinches` false every loop is triangulated
// as TriangulateHole does.
std::vector<HolePatch> TriangulateHoles(const MeshTopology& topology,
                                        const std::vector<int>& loops,
                                        TriangleMesh* mesh,
                                        bool weld_pinches = true);

// Drops the vertices that TriangulateHoles welded away, renumbering the
// others (their order kept) in the mesh, its vertex properties and file
// indices, and the patches' new vertices; returns the new index of every
// old vertex, a dropped copy's being its kept vertex's.
std::vector<int> RemoveWeldedCopies(std::vector<HolePatch>* patches,
                                    TriangleMesh* mesh);

struct RefinementOptions {
  // Liepa's density factor alpha: a triangle is split while
  // alpha |centroid - corner| exceeds the local edge length.
  double density = 1.4142135623730951;
  int max_rounds = 50;
};

// Refines every patch in place: adds vertices at the end of
// mesh->positions and rewrites the patches' triangles (which stay at the end
// of mesh->triangles, patch after patch).  `topology` is that of the mesh
// before TriangulateHoles (it supplies the edge lengths around each hole).
void RefineHolePatches(const MeshTopology& topology,
                       const RefinementOptions& options,
                       std::vector<HolePatch>* patches, TriangleMesh* mesh);

// Moves the vertices with free[v] != 0 to the least-squares solution of
// L x = 0, L the uniform umbrella Laplacian of `mesh` (x_v - mean of the
// neighbours), with every other vertex held.
void InitialFairing(const MeshTopology& topology, const std::vector<char>& free,
                    TriangleMesh* mesh);

}  // namespace willmore

#endif  // WILLMORE_HOLE_FILLING_H_
