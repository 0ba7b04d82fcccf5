#include "nested_dissection.h"

#include <algorithm>
#include <utility>

namespace willmore {
namespace {

// Compressed adjacency: neighbours of v are adjacency[offsets[v] ..
// offsets[v + 1]).
struct Graph {
  std::vector<int> offsets;
  std::vector<int> adjacency;
};

Graph TermGraph(const WillmoreEnergy& energy) {
  const std::vector<std::vector<int>> neighbourhoods =
      TermNeighbourhoods(energy);
  const int num_vertices = static_cast<int>(neighbourhoods.size());
  Graph graph;
  graph.offsets.assign(num_vertices + 1, 0);
  for (int v = 0; v < num_vertices; ++v) {
    for (int u : neighbourhoods[v]) {
      if (u != v) graph.adjacency.push_back(u);
    }
    graph.offsets[v + 1] = static_cast<int>(graph.adjacency.size());
  }
  return graph;
}

class Dissection {
 public:
  Dissection(const Graph& graph, const Eigen::Matrix3Xd& positions, int layers,
             int leaf_size)
      : graph_(graph),
        positions_(positions),
        layers_(std::max(1, layers)),
        leaf_size_(std::max(1, leaf_size)),
        part_(positions.cols(), -1) {}

  // Appends the parts of `vertices` to `parts`, in elimination order.
  void Order(std::vector<int> vertices, std::vector<std::vector<int>>* parts) {
    if (vertices.empty()) return;
    if (static_cast<int>(vertices.size()) <= leaf_size_) {
      parts->push_back(std::move(vertices));
      return;
    }
    // The median across the axis of largest spread.
    Eigen::Vector3d low = positions_.col(vertices[0]);
    Eigen::Vector3d high = low;
    for (int v : vertices) {
      low = low.cwiseMin(positions_.col(v));
      high = high.cwiseMax(positions_.col(v));
    }
    int axis = 0;
    (high - low).maxCoeff(&axis);
    const auto middle = vertices.begin() + vertices.size() / 2;
    std::nth_element(vertices.begin(), middle, vertices.end(),
                     [this, axis](int a, int b) {
                       return positions_(axis, a) < positions_(axis, b);
                     });
    // Parts: first (the left half), first + 1 (the right half), and
    // first + 2 (the separator, grown layer by layer into the left half:
    // its vertices within `layers_` edges of the right half).
    const int first = next_part_;
    next_part_ += 3;
    for (auto it = vertices.begin(); it != vertices.end(); ++it)
      part_[*it] = it < middle ? first : first + 1;
    std::vector<int> right(middle, vertices.end()), separator;
    std::vector<int> frontier = right;
    for (int layer = 0; layer < layers_; ++layer) {
      std::vector<int> next;
      for (int v : frontier) {
        for (int k = graph_.offsets[v]; k < graph_.offsets[v + 1]; ++k) {
          const int u = graph_.adjacency[k];
          if (part_[u] != first) continue;
          part_[u] = first + 2;
          next.push_back(u);
        }
      }
      separator.insert(separator.end(), next.begin(), next.end());
      frontier = std::move(next);
    }
    std::vector<int> left;
    for (auto it = vertices.begin(); it != middle; ++it) {
      if (part_[*it] == first) left.push_back(*it);
    }
    vertices.clear();
    vertices.shrink_to_fit();
    Order(std::move(left), parts);
    Order(std::move(right), parts);
    if (!separator.empty()) parts->push_back(std::move(separator));
  }

 private:
  const Graph& graph_;
  const Eigen::Matrix3Xd& positions_;
  int layers_;
  int leaf_size_;
  std::vector<int> part_;  // the part each vertex was last put into
  int next_part_ = 0;
};

}  // namespace

std::vector<std::vector<int>> NestedDissectionParts(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xd& positions,
    const std::vector<int>& vertices, int graph_power, int leaf_size) {
  const Graph graph = TermGraph(energy);
  Dissection dissection(graph, positions, graph_power, leaf_size);
  std::vector<std::vector<int>> parts;
  dissection.Order(vertices, &parts);
  return parts;
}

std::vector<int> NestedDissectionOrder(const WillmoreEnergy& energy,
                                       const Eigen::Matrix3Xd& positions,
                                       const std::vector<int>& vertices,
                                       int graph_power, int leaf_size) {
  std::vector<int> order;
  order.reserve(vertices.size());
  for (const std::vector<int>& part : NestedDissectionParts(
           energy, positions, vertices, graph_power, leaf_size)) {
    order.insert(order.end(), part.begin(), part.end());
  }
  return order;
}

}  // namespace willmore
