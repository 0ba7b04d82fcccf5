#include "known_patches.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <thread>

namespace willmore {
namespace {

// Vertex-to-triangle incidence, in compressed rows.
struct VertexTriangles {
  std::vector<int> start, triangles;
};

VertexTriangles IncidentTriangles(const Eigen::Matrix3Xi& triangles,
                                  int num_vertices) {
  VertexTriangles incidence;
  incidence.start.assign(num_vertices + 1, 0);
  for (int t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c) ++incidence.start[triangles(c, t) + 1];
  for (int v = 0; v < num_vertices; ++v)
    incidence.start[v + 1] += incidence.start[v];
  incidence.triangles.resize(incidence.start[num_vertices]);
  std::vector<int> next(incidence.start.begin(), incidence.start.end() - 1);
  for (int t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c)
      incidence.triangles[next[triangles(c, t)]++] = t;
  return incidence;
}

// Breadth-first ring distances over the mesh's edges from `sources` (at
// distance 0), no farther than `limit` rings; -1 beyond, or where `allowed`
// (if not empty) is 0.  Touches only what it reaches.
class RingSearch {
 public:
  RingSearch(const Eigen::Matrix3Xi& triangles,
             const VertexTriangles& incidence, int num_vertices)
      : triangles_(triangles), incidence_(incidence), ring_(num_vertices, -1) {}

  // The vertices reached, in order of distance.
  const std::vector<int>& Run(const std::vector<int>& sources, int limit,
                              const std::vector<char>& allowed = {}) {
    for (int v : reached_) ring_[v] = -1;
    reached_ = sources;
    for (int v : sources) ring_[v] = 0;
    for (size_t i = 0; i < reached_.size(); ++i) {
      const int v = reached_[i];
      if (ring_[v] == limit) continue;
      for (int k = incidence_.start[v]; k < incidence_.start[v + 1]; ++k) {
        for (int c = 0; c < 3; ++c) {
          const int w = triangles_(c, incidence_.triangles[k]);
          if (ring_[w] >= 0 || (!allowed.empty() && !allowed[w])) continue;
          ring_[w] = ring_[v] + 1;
          reached_.push_back(w);
        }
      }
    }
    return reached_;
  }
  int ring(int v) const { return ring_[v]; }

 private:
  const Eigen::Matrix3Xi& triangles_;
  const VertexTriangles& incidence_;
  std::vector<int> ring_;
  std::vector<int> reached_;
};

// True when v's triangles close around it: every neighbour lies on exactly
// two of them.
bool IsInteriorVertex(const Eigen::Matrix3Xi& triangles,
                      const VertexTriangles& incidence, int v) {
  std::vector<int> neighbours;
  for (int k = incidence.start[v]; k < incidence.start[v + 1]; ++k)
    for (int c = 0; c < 3; ++c) {
      const int w = triangles(c, incidence.triangles[k]);
      if (w != v) neighbours.push_back(w);
    }
  if (neighbours.empty()) return false;
  std::sort(neighbours.begin(), neighbours.end());
  for (size_t i = 0; i < neighbours.size();) {
    size_t j = i;
    while (j < neighbours.size() && neighbours[j] == neighbours[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return true;
}

}  // namespace

KnownPatches SelectKnownPatches(const Eigen::Matrix3Xd& positions,
                                const Eigen::Matrix3Xi& triangles,
                                const std::vector<char>& fixed,
                                int num_patches) {
  KnownPatches patches;
  const int n = static_cast<int>(positions.cols());
  const VertexTriangles incidence = IncidentTriangles(triangles, n);
  RingSearch search(triangles, incidence, n);
  // The depth: rings from the held vertices, within the free region.
  std::vector<int> free_vertices, rim;
  for (int v = 0; v < n; ++v) {
    if (fixed[v]) continue;
    free_vertices.push_back(v);
  }
  if (free_vertices.empty()) return patches;
  {
    std::vector<char> is_free(n, 0);
    for (int v : free_vertices) is_free[v] = 1;
    for (int v : free_vertices) {
      bool next_to_held = false;
      for (int k = incidence.start[v]; k < incidence.start[v + 1]; ++k)
        for (int c = 0; c < 3; ++c)
          next_to_held |= !is_free[triangles(c, incidence.triangles[k])];
      if (next_to_held) rim.push_back(v);
    }
    if (rim.empty()) return patches;
    for (int v : search.Run(rim, n, is_free))
      patches.depth = std::max(patches.depth, search.ring(v) + 1);
    // The largest connected part of the free region: several regions
    // restored at once are each a problem of their own size.
    std::vector<char> seen(n, 0);
    for (int v : free_vertices) {
      if (seen[v]) continue;
      const std::vector<int>& part = search.Run({v}, n, is_free);
      for (int w : part) seen[w] = 1;
      patches.patch_size =
          std::max(patches.patch_size, static_cast<int>(part.size()));
    }
  }
  const int gap = 2 * patches.depth + 3;
  std::vector<int> ring;
  {
    const std::vector<int>& reached = search.Run(free_vertices, gap + 8);
    int nearest = -1;
    for (int v : reached) {
      const int r = search.ring(v);
      if (r < gap || (nearest >= 0 && r > nearest)) continue;
      if (!IsInteriorVertex(triangles, incidence, v)) continue;
      nearest = r;
      ring.push_back(v);
    }
  }
  std::vector<int> centres;
  if (!ring.empty()) centres.push_back(ring.front());
  while (static_cast<int>(centres.size()) < num_patches) {
    // The ring vertex farthest from the centres so far.
    double farthest = 0;
    int pick = -1;
    for (int v : ring) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int c : centres) {
        nearest = std::min(nearest,
                           (positions.col(v) - positions.col(c)).squaredNorm());
      }
      if (nearest > farthest) {
        farthest = nearest;
        pick = v;
      }
    }
    if (pick < 0) break;
    centres.push_back(pick);
  }
  std::vector<char> patch_fixed(n, 1);
  for (int centre : centres) {
    // As many free vertices as the region's largest part, the nearest to
    // the centre (rings of the mesh), at most 2 depth rings out.
    std::vector<int> ball;
    for (int v : search.Run({centre}, gap - 3)) {
      if (static_cast<int>(ball.size()) == patches.patch_size) break;
      if (IsInteriorVertex(triangles, incidence, v)) ball.push_back(v);
    }
    for (int v : ball) patch_fixed[v] = 0;
    patches.regions.push_back(
        ExtractSolveRegion(positions, triangles, patch_fixed));
    for (int v : ball) patch_fixed[v] = 1;
  }
  return patches;
}

void ScoreEachPatch(int num_patches, int num_threads,
                    const std::function<void(std::size_t)>& score) {
  if (num_patches <= 0) return;
  if (num_threads <= 0)
    num_threads = static_cast<int>(std::thread::hardware_concurrency());
  num_threads = std::clamp(num_threads, 1, num_patches);
  std::atomic<std::size_t> next_patch{0};
  const std::size_t end = static_cast<std::size_t>(num_patches);
  auto work = [&] {
    for (std::size_t p = next_patch++; p < end; p = next_patch++) score(p);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < num_threads; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
}

}  // namespace willmore
