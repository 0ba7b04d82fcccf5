#include "evolver_format.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <unordered_map>

namespace willmore {

std::string EvolverDatafile(const TriangleMesh& mesh,
                            const std::vector<char>& fixed) {
  std::string text =
      "// written by willmore\n"
      "quantity willmore energy method circle_willmore global\n\nvertices\n";
  char line[160];
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    std::snprintf(line, sizeof(line), "%d %.17g %.17g %.17g%s\n", v + 1,
                  mesh.positions(0, v), mesh.positions(1, v),
                  mesh.positions(2, v),
                  !fixed.empty() && fixed[v] ? " fixed" : "");
    text += line;
  }
  // Each undirected edge once, numbered from 1 in order of appearance,
  // oriented from the first triangle's halfedge.
  std::unordered_map<std::uint64_t, int> edge_of;
  std::string edges = "\nedges\n", faces = "\nfaces\n";
  int num_edges = 0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    int signed_edges[3];
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.triangles(c, t), b = mesh.triangles((c + 1) % 3, t);
      const std::uint64_t key =
          (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      auto it = edge_of.find(key);
      if (it == edge_of.end()) {
        it = edge_of.emplace(key, ++num_edges).first;
        std::snprintf(line, sizeof(line), "%d %d %d\n", num_edges, a + 1,
                      b + 1);
        edges += line;
        signed_edges[c] = num_edges;
      } else {
        // The edge was stored from its other triangle, running b -> a.
        signed_edges[c] = -it->second;
      }
    }
    std::snprintf(line, sizeof(line), "%d %d %d %d\n", t + 1, signed_edges[0],
                  signed_edges[1], signed_edges[2]);
    faces += line;
  }
  return text + edges + faces + "\nread\nset facet tension 0\n";
}

}  // namespace willmore
