#include "willmore/vertex_constraints.h"

namespace willmore {

std::vector<char> FixedBoundaryVertices(const MeshTopology& topology, int rings,
                                        const std::vector<bool>& loop_is_free) {
  std::vector<char> fixed(topology.num_vertices, 0);
  std::vector<int> front;
  for (int v = 0; v < topology.num_vertices; ++v) {
    const int loop = topology.loop_of_vertex[v];
    if (loop < 0) continue;
    const bool free =
        loop < static_cast<int>(loop_is_free.size()) && loop_is_free[loop];
    if (!free) {
      fixed[v] = 1;
      front.push_back(v);
    }
  }
  // Grow the fixed set ring by ring.
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int v : front) {
      for (int k = topology.ring_offsets[v]; k < topology.ring_offsets[v + 1];
           ++k) {
        const int u = topology.ring_neighbors[k];
        if (!fixed[u]) {
          fixed[u] = 1;
          next.push_back(u);
        }
      }
    }
    front.swap(next);
  }
  return fixed;
}

std::vector<char> FixedVerticesFor(const MeshTopology& topology,
                                   const EnergyOptions& options, int rings) {
  std::vector<bool> free(topology.num_boundary_loops(),
                         options.boundary == BoundaryMode::kFree);
  for (size_t l = 0; l < options.free_loops.size() && l < free.size(); ++l) {
    free[l] = options.free_loops[l];
  }
  return FixedBoundaryVertices(topology, rings, free);
}

int FreeVerticesWithoutHeldSurroundings(const Eigen::Matrix3Xi& triangles,
                                        const std::vector<char>& fixed) {
  const int n = static_cast<int>(fixed.size());
  const std::vector<std::vector<int>> neighbours =
      VertexNeighbours(triangles, n);
  // Spread from the free vertices next to a held one through free ones.
  std::vector<char> reached(n, 0);
  std::vector<int> queue;
  for (int v = 0; v < n; ++v) {
    if (fixed[v]) continue;
    for (int w : neighbours[v]) {
      if (fixed[w]) {
        reached[v] = 1;
        queue.push_back(v);
        break;
      }
    }
  }
  for (size_t next = 0; next < queue.size(); ++next) {
    for (int w : neighbours[queue[next]]) {
      if (!fixed[w] && !reached[w]) {
        reached[w] = 1;
        queue.push_back(w);
      }
    }
  }
  int unreached = 0;
  for (int v = 0; v < n; ++v) unreached += !fixed[v] && !reached[v];
  return unreached;
}

}  // namespace willmore
