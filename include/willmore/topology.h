// Connectivity of a validated TriangleMesh: halfedges, the diamonds of the
// interior edges, vertex rings and boundary loops.
//
// Halfedge h = 3 f + c of triangle f runs from corner c to corner c + 1
// (mod 3); its face lies on its left.
//
// Nothing here needs the faces to be consistently oriented: beta is
// symmetric under reversing the diamond's cycle, so a diamond is the edge
// and its two opposite vertices whatever the faces' orientations, and the
// rings and loops are walked across edges, not along halfedge directions.
// A mesh that cannot be oriented (a Moebius strip, a Klein bottle) has
// consistently_oriented false; on an oriented one the rings run
// counter-clockwise and the loops keep the surface on their left.
#ifndef WILLMORE_TOPOLOGY_H_
#define WILLMORE_TOPOLOGY_H_

#include <array>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {

// The diamond of an interior edge (i, j), whose triangles are (i, j, l) and
// (j, i, k), stored as the cycle (k, j, l, i) of the paper's Figure 1.  The
// cycle runs around the two triangles in their orientation (in the first
// triangle's where the two disagree), and the edge
// vectors a = v_j - v_k, b = v_l - v_j, c = v_i - v_l, d = v_k - v_i are
// the differences of consecutive cycle entries.
struct Diamond {
  std::array<int, 4> cycle;  // k, j, l, i
  int k() const { return cycle[0]; }
  int j() const { return cycle[1]; }
  int l() const { return cycle[2]; }
  int i() const { return cycle[3]; }
};

// A boundary edge from `from` to `to` of the triangle (from, to, opposite).
struct BoundaryEdge {
  int from;
  int to;
  int opposite;
  int triangle;
};

struct MeshTopology {
  int num_vertices = 0;
  // opposite[h] is the halfedge running the other way, or -1 on a boundary.
  std::vector<int> opposite;
  // One diamond per interior edge, ordered by the edge's first halfedge.
  std::vector<Diamond> diamonds;
  std::vector<BoundaryEdge> boundary_edges;
  // Each loop lists its vertices in the direction of its boundary edges
  // (the surface lies on the left).
  std::vector<std::vector<int>> boundary_loops;
  // Loop of each vertex, or -1 for an interior vertex.
  std::vector<int> loop_of_vertex;
  // The one-ring of vertex v, in counter-clockwise order, is
  // ring_neighbors[ring_offsets[v] .. ring_offsets[v + 1]); for a boundary
  // vertex it starts and ends at its two boundary neighbours.
  std::vector<int> ring_offsets;
  std::vector<int> ring_neighbors;

  int num_interior_edges() const { return static_cast<int>(diamonds.size()); }
  int num_boundary_edges() const {
    return static_cast<int>(boundary_edges.size());
  }
  int num_edges() const { return num_interior_edges() + num_boundary_edges(); }
  int num_boundary_loops() const {
    return static_cast<int>(boundary_loops.size());
  }
  // False when two triangles run through a shared edge in the same
  // direction: after validation (which re-orients every orientable mesh),
  // a mesh that cannot be oriented.  Volume, normals and hole patches need
  // an orientation; W does not.
  bool consistently_oriented = true;

  bool is_boundary_vertex(int v) const { return loop_of_vertex[v] >= 0; }
  bool is_closed() const { return boundary_edges.empty(); }
};

// Requires a mesh that passed mesh_validation.h (manifold).
MeshTopology BuildTopology(const TriangleMesh& mesh);

// The distinct neighbours of every vertex through the triangles' sides,
// ascending; from the triangles alone, so any triangle soup will do (an
// isolated vertex gets none).
std::vector<std::vector<int>> VertexNeighbours(
    const Eigen::Matrix3Xi& triangles, int num_vertices);

}  // namespace willmore

#endif  // WILLMORE_TOPOLOGY_H_
