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
  auto prev = [](int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; };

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

  // Diamonds and boundary edges, in halfedge order.
  std::vector<int> boundary_out(mesh.num_vertices(), -1);
  for (int h = 0; h < num_halfedges; ++h) {
    const int o = topology.opposite[h];
    if (o < 0) {
      topology.boundary_edges.push_back({from(h), to(h), third(h), h / 3});
      if (boundary_out[from(h)] >= 0) {
        throw std::invalid_argument("BuildTopology: non-manifold vertex");
      }
      boundary_out[from(h)] = h;
    } else if (h < o) {
      // h = i -> j in (i, j, l); o = j -> i in (j, i, k).
      topology.diamonds.push_back({{third(o), to(h), third(h), from(h)}});
    }
  }

  // Boundary loops: follow each boundary halfedge to the next one.
  topology.loop_of_vertex.assign(mesh.num_vertices(), -1);
  for (int start = 0; start < mesh.num_vertices(); ++start) {
    if (boundary_out[start] < 0 || topology.loop_of_vertex[start] >= 0)
      continue;
    const int loop = static_cast<int>(topology.boundary_loops.size());
    std::vector<int> vertices;
    int v = start;
    do {
      topology.loop_of_vertex[v] = loop;
      vertices.push_back(v);
      v = to(boundary_out[v]);
    } while (v != start);
    topology.boundary_loops.push_back(std::move(vertices));
  }

  // Rings: rotate counter-clockwise around each vertex through
  // h -> opposite(prev(h)), starting at the outgoing boundary halfedge if
  // there is one.
  std::vector<int> outgoing(mesh.num_vertices(), -1);
  for (int h = 0; h < num_halfedges; ++h) {
    if (outgoing[from(h)] < 0) outgoing[from(h)] = h;
  }
  topology.ring_offsets.assign(mesh.num_vertices() + 1, 0);
  topology.ring_neighbors.reserve(num_halfedges +
                                  topology.boundary_edges.size());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    topology.ring_offsets[v] = static_cast<int>(topology.ring_neighbors.size());
    const int first = boundary_out[v] >= 0 ? boundary_out[v] : outgoing[v];
    // A vertex in no triangle has no ring to walk (validated meshes have
    // none; one made in memory may).
    if (first < 0) {
      throw std::invalid_argument("BuildTopology: vertex " + std::to_string(v) +
                                  " is in no triangle");
    }
    int h = first;
    for (;;) {
      topology.ring_neighbors.push_back(to(h));
      const int back = topology.opposite[prev(h)];
      if (back < 0) {
        // Reached the boundary edge coming into v.
        topology.ring_neighbors.push_back(from(prev(h)));
        break;
      }
      h = back;
      if (h == first) break;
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
