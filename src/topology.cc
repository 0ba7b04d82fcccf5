#include "willmore/topology.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace willmore {

MeshTopology BuildTopology(const TriangleMesh& mesh) {
  const int num_faces = mesh.num_triangles();
  const int num_halfedges = 3 * num_faces;
  auto from = [&](int h) { return mesh.triangles(h % 3, h / 3); };
  auto to = [&](int h) { return mesh.triangles((h % 3 + 1) % 3, h / 3); };
  auto third = [&](int h) { return mesh.triangles((h % 3 + 2) % 3, h / 3); };

  MeshTopology topology;
  topology.num_vertices = mesh.num_vertices();

  // Pair halfedges: bucket them by their smaller vertex (a counting sort,
  // linear in the mesh), then match each bucket's entries on the larger
  // vertex.  A bucket holds about twice the vertex's valence, so sorting
  // within it is cheap where sorting all 3F halfedges on the edge was the
  // largest cost of the whole construction.
  const int n = mesh.num_vertices();
  std::vector<int> bucket_offsets(n + 1, 0);
  for (int h = 0; h < num_halfedges; ++h)
    ++bucket_offsets[std::min(from(h), to(h)) + 1];
  for (int v = 0; v < n; ++v) bucket_offsets[v + 1] += bucket_offsets[v];
  // (larger vertex, halfedge) in bucket order.
  std::vector<std::pair<int, int>> buckets(num_halfedges);
  {
    std::vector<int> next(bucket_offsets.begin(), bucket_offsets.end() - 1);
    for (int h = 0; h < num_halfedges; ++h) {
      buckets[next[std::min(from(h), to(h))]++] = {std::max(from(h), to(h)), h};
    }
  }
  topology.opposite.assign(num_halfedges, -1);
  for (int v = 0; v < n; ++v) {
    const auto begin = buckets.begin() + bucket_offsets[v];
    const auto end = buckets.begin() + bucket_offsets[v + 1];
    std::sort(begin, end);
    for (auto s = begin; s != end;) {
      auto e = s + 1;
      while (e != end && e->first == s->first) ++e;
      if (e - s > 2) {
        throw std::invalid_argument("BuildTopology: non-manifold edge");
      }
      if (e - s == 2) {
        topology.opposite[s->second] = (s + 1)->second;
        topology.opposite[(s + 1)->second] = s->second;
      }
      s = e;
    }
  }

  // Diamonds and boundary edges, in halfedge order.  The diamond of h's
  // edge is (third(o), to(h), third(h), from(h)) whichever way o runs.
  std::vector<int> boundary_count(n, 0);
  std::vector<int> boundary_out(n, -1);
  topology.diamonds.reserve(num_halfedges / 2);
  for (int h = 0; h < num_halfedges; ++h) {
    const int o = topology.opposite[h];
    if (o < 0) {
      topology.boundary_edges.push_back({from(h), to(h), third(h), h / 3});
      if (++boundary_count[from(h)] > 2 || ++boundary_count[to(h)] > 2) {
        throw std::invalid_argument("BuildTopology: non-manifold vertex");
      }
      if (boundary_out[from(h)] < 0) boundary_out[from(h)] = h;
    } else if (h < o) {
      if (from(h) == from(o)) topology.consistently_oriented = false;
      // h = i -> j in (i, j, l); o = j -> i in (j, i, k).
      topology.diamonds.push_back({{third(o), to(h), third(h), from(h)}});
    }
  }
  // The boundary edges at each vertex (two on a manifold boundary).
  std::vector<std::array<int, 2>> boundary_neighbours(n, {-1, -1});
  for (const BoundaryEdge& e : topology.boundary_edges) {
    for (const auto& [a, b] : {std::pair<int, int>{e.from, e.to},
                               std::pair<int, int>{e.to, e.from}}) {
      boundary_neighbours[a][boundary_neighbours[a][0] < 0 ? 0 : 1] = b;
    }
  }

  // Boundary loops: from each vertex to the boundary neighbour it was not
  // reached from.  The first step follows a boundary halfedge out of the
  // start, so that on an oriented mesh the loop runs along its halfedges
  // (the surface on the left).
  topology.loop_of_vertex.assign(mesh.num_vertices(), -1);
  for (int start = 0; start < mesh.num_vertices(); ++start) {
    if (boundary_count[start] == 0 || topology.loop_of_vertex[start] >= 0)
      continue;
    const int loop = static_cast<int>(topology.boundary_loops.size());
    std::vector<int> vertices;
    int previous = -1;
    int v = start;
    int next = boundary_out[start] >= 0 ? to(boundary_out[start])
                                        : boundary_neighbours[start][0];
    do {
      topology.loop_of_vertex[v] = loop;
      vertices.push_back(v);
      previous = v;
      v = next;
      const std::array<int, 2>& around = boundary_neighbours[v];
      next = around[0] == previous ? around[1] : around[0];
    } while (v != start);
    topology.boundary_loops.push_back(std::move(vertices));
  }

  // Rings: around each vertex v from face to face across the edges at v.
  // In a face (v, u, w) entered across the edge (v, u), the ring's next
  // neighbour is w, and the walk crosses (v, w) into the next face.  It
  // starts at an outgoing boundary halfedge if there is one (any boundary
  // edge on an unoriented mesh), else at v's first outgoing halfedge, so
  // that on an oriented mesh the ring runs counter-clockwise.
  std::vector<int> outgoing(mesh.num_vertices(), -1);
  std::vector<int> incoming_boundary(mesh.num_vertices(), -1);
  for (int h = 0; h < num_halfedges; ++h) {
    if (outgoing[from(h)] < 0) outgoing[from(h)] = h;
    if (topology.opposite[h] < 0 && incoming_boundary[to(h)] < 0)
      incoming_boundary[to(h)] = h;
  }
  // The halfedge of face f on the edge (a, b), either way.
  auto side = [&](int f, int a, int b) {
    for (int c = 0; c < 3; ++c) {
      const int h = 3 * f + c;
      if ((from(h) == a && to(h) == b) || (from(h) == b && to(h) == a))
        return h;
    }
    return -1;
  };
  topology.ring_offsets.assign(mesh.num_vertices() + 1, 0);
  topology.ring_neighbors.reserve(num_halfedges +
                                  topology.boundary_edges.size());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    topology.ring_offsets[v] = static_cast<int>(topology.ring_neighbors.size());
    int first_face = -1, entry = -1;
    if (boundary_out[v] >= 0) {
      first_face = boundary_out[v] / 3;
      entry = to(boundary_out[v]);
    } else if (incoming_boundary[v] >= 0) {
      // An unoriented mesh's boundary vertex whose boundary edges both
      // come in.
      first_face = incoming_boundary[v] / 3;
      entry = from(incoming_boundary[v]);
    } else if (outgoing[v] >= 0) {
      first_face = outgoing[v] / 3;
      entry = to(outgoing[v]);
    }
    // A vertex in no triangle has no ring to walk (validated meshes have
    // none; one made in memory may).
    if (first_face < 0) {
      throw std::invalid_argument("BuildTopology: vertex " + std::to_string(v) +
                                  " is in no triangle");
    }
    int face = first_face, u = entry;
    for (;;) {
      topology.ring_neighbors.push_back(u);
      int w = -1;
      for (int c = 0; c < 3; ++c) {
        const int corner = mesh.triangles(c, face);
        if (corner != v && corner != u) w = corner;
      }
      const int crossing = topology.opposite[side(face, v, w)];
      if (crossing < 0) {
        // Reached the boundary edge (v, w).
        topology.ring_neighbors.push_back(w);
        break;
      }
      face = crossing / 3;
      u = w;
      if (face == first_face) break;
    }
  }
  topology.ring_offsets[mesh.num_vertices()] =
      static_cast<int>(topology.ring_neighbors.size());
  return topology;
}

std::vector<std::vector<int>> VertexNeighbours(const Eigen::Matrix3Xi& t,
                                               int num_vertices) {
  std::vector<std::vector<int>> neighbours(num_vertices);
  for (int f = 0; f < t.cols(); ++f) {
    for (int c = 0; c < 3; ++c) {
      neighbours[t(c, f)].push_back(t((c + 1) % 3, f));
      neighbours[t(c, f)].push_back(t((c + 2) % 3, f));
    }
  }
  for (std::vector<int>& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
}

}  // namespace willmore
