#include "willmore/mesh_validation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace willmore {
namespace {

using Triangle = std::array<int, 3>;

// One directed edge of a triangle: triangle t runs from `from` to `to`.
struct Halfedge {
  uint64_t key;  // (min vertex, max vertex), packed
  int triangle;
  int from;
  int to;
};

uint64_t EdgeKey(int a, int b) {
  const uint64_t lo = static_cast<uint32_t>(std::min(a, b));
  const uint64_t hi = static_cast<uint32_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// Sorts `items` by `less`, a strict total order that `bucket` (an index in
// [0, num_buckets)) refines: items in a lower bucket come first.  A counting
// sort into the buckets, then a comparison sort within each: linear in the
// items when the buckets are small, as a vertex's are (a comparison sort of
// the whole took a third of loading a 655k-vertex mesh).
template <typename T, typename Bucket, typename Less>
void BucketSort(int num_buckets, Bucket bucket, Less less,
                std::vector<T>* items) {
  std::vector<int> start(num_buckets + 1, 0);
  for (const T& item : *items) ++start[bucket(item) + 1];
  for (int b = 0; b < num_buckets; ++b) start[b + 1] += start[b];
  std::vector<T> sorted(items->size());
  std::vector<int> next(start.begin(), start.end() - 1);
  for (const T& item : *items) sorted[next[bucket(item)]++] = item;
  for (int b = 0; b < num_buckets; ++b) {
    if (start[b + 1] - start[b] > 1)
      std::sort(sorted.begin() + start[b], sorted.begin() + start[b + 1], less);
  }
  items->swap(sorted);
}

// Halfedges of the live triangles, grouped by undirected edge, each group
// sorted by triangle index.
std::vector<Halfedge> SortedHalfedges(const std::vector<Triangle>& triangles,
                                      const std::vector<char>& alive,
                                      int num_vertices) {
  std::vector<Halfedge> halfedges;
  halfedges.reserve(3 * triangles.size());
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    if (!alive[t]) continue;
    for (int c = 0; c < 3; ++c) {
      const int a = triangles[t][c], b = triangles[t][(c + 1) % 3];
      halfedges.push_back({EdgeKey(a, b), t, a, b});
    }
  }
  BucketSort(
      num_vertices,
      [](const Halfedge& h) { return static_cast<int>(h.key >> 32); },
      [](const Halfedge& x, const Halfedge& y) {
        return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
      },
      &halfedges);
  return halfedges;
}

// Calls visit(begin, end) for each group of halfedges on one edge.
template <typename Visit>
void ForEachEdge(const std::vector<Halfedge>& halfedges, Visit visit) {
  size_t begin = 0;
  while (begin < halfedges.size()) {
    size_t end = begin + 1;
    while (end < halfedges.size() &&
           halfedges[end].key == halfedges[begin].key) {
      ++end;
    }
    visit(begin, end);
    begin = end;
  }
}

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void Union(int a, int b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<int> parent_;
};

int CornerOf(const Triangle& triangle, int vertex) {
  for (int c = 0; c < 3; ++c) {
    if (triangle[c] == vertex) return c;
  }
  return -1;
}

// The shared state of the checks: triangles in file vertex indices, the
// polygon each came from, and which are still alive (repair drops some).
class Validator {
 public:
  Validator(const PolygonSoup& soup, const std::string& path,
            const MeshRepairOptions& options, MeshRepairReport* report)
      : soup_(soup), path_(path), repair_(options.repair), report_(*report) {}

  TriangleMesh Run() {
    if (soup_.polygons.empty()) {
      throw InputError(path_ + ": empty mesh: the file has no faces");
    }
    CheckPolygonsAndTriangulate();
    CheckDegenerateTriangles();
    CheckDuplicates();
    // A repair can create new problems (dropping a face can pinch a vertex),
    // so it repeats until a pass changes nothing.
    for (;;) {
      const int removed_before = report_.removed_faces();
      CheckEdges();
      CheckVertexFans();
      if (!repair_ || report_.removed_faces() == removed_before) break;
    }
    if (repair_) KeepLargestComponent();
    if (std::none_of(alive_.begin(), alive_.end(), [](char a) { return a; })) {
      throw InputError(path_ + ": empty mesh: no valid face is left");
    }
    return Compact();
  }

 private:
  // Reports a problem: refuses the file, or (repair) drops the triangle.
  void Offend(int triangle, int* counter, const std::string& what) {
    if (!repair_) {
      throw InputError(path_ + ": " + DescribeFace(soup_, source_[triangle]) +
                       ": " + what);
    }
    if (alive_[triangle]) {
      alive_[triangle] = 0;
      halfedges_current_ = false;
      ++*counter;
    }
  }

  // Every vertex index of triangles_ is below this (out-of-range polygons
  // are refused or dropped first).
  int num_points() const { return static_cast<int>(soup_.points.size()); }

  // The live triangles' halfedges sorted by edge (SortedHalfedges), kept
  // until a triangle dies or flips: strict loading sorts them once where
  // the edge, orientation and fan checks each sorted them again.
  const std::vector<Halfedge>& Halfedges() {
    if (!halfedges_current_) {
      halfedges_ = SortedHalfedges(triangles_, alive_, num_points());
      halfedges_current_ = true;
    }
    return halfedges_;
  }

  void CheckPolygonsAndTriangulate() {
    const long long num_points = static_cast<long long>(soup_.points.size());
    std::vector<char> finite(num_points, 1);
    for (long long v = 0; v < num_points; ++v) {
      if (!soup_.points[v].allFinite()) {
        if (!repair_) {
          throw InputError(path_ + ": " + DescribeVertex(soup_, v) +
                           ": non-finite coordinate");
        }
        finite[v] = 0;
      }
    }
    for (size_t p = 0; p < soup_.polygons.size(); ++p) {
      const std::vector<long long>& polygon = soup_.polygons[p];
      bool usable = true;
      for (long long index : polygon) {
        if (index < 0 || index >= num_points) {
          if (!repair_) {
            throw InputError(
                path_ + ": " + DescribeFace(soup_, p) + ": vertex index " +
                std::to_string(index) + " is out of range (the file has " +
                std::to_string(num_points) + " vertices, counted from 0)");
          }
          usable = false;
        } else if (!finite[index]) {
          usable = false;
        }
      }
      if (!usable) {
        ++report_.faces_with_bad_vertices;
        continue;
      }
      std::vector<long long> sorted = polygon;
      std::sort(sorted.begin(), sorted.end());
      const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
      if (repeated != sorted.end()) {
        if (!repair_) {
          throw InputError(path_ + ": " + DescribeFace(soup_, p) +
                           ": repeats vertex " + std::to_string(*repeated));
        }
        ++report_.degenerate_faces;
        continue;
      }
      for (size_t i = 1; i + 1 < polygon.size(); ++i) {
        triangles_.push_back({static_cast<int>(polygon[0]),
                              static_cast<int>(polygon[i]),
                              static_cast<int>(polygon[i + 1])});
        source_.push_back(static_cast<int>(p));
      }
    }
    alive_.assign(triangles_.size(), 1);
  }

  void CheckDegenerateTriangles() {
    constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
    for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
      const Triangle& tri = triangles_[t];
      const Eigen::Vector3d& p0 = soup_.points[tri[0]];
      const Eigen::Vector3d& p1 = soup_.points[tri[1]];
      const Eigen::Vector3d& p2 = soup_.points[tri[2]];
      const Eigen::Vector3d e[3] = {p1 - p0, p2 - p1, p0 - p2};
      double longest = 0;
      bool zero_edge = false;
      for (int c = 0; c < 3; ++c) {
        const double length = e[c].norm();
        longest = std::max(longest, length);
        if (length == 0) {
          Offend(t, &report_.degenerate_faces,
                 "zero-length edge: vertices " + std::to_string(tri[c]) +
                     " and " + std::to_string(tri[(c + 1) % 3]) +
                     " are at the same position");
          zero_edge = true;
          break;
        }
      }
      if (zero_edge) continue;
      // Twice the area, against what roundoff alone could produce.
      if (e[0].cross(e[1]).norm() <= 8 * kEpsilon * longest * longest) {
        Offend(t, &report_.degenerate_faces,
               "zero area: vertices " + std::to_string(tri[0]) + ", " +
                   std::to_string(tri[1]) + " and " + std::to_string(tri[2]) +
                   " are collinear");
      }
    }
  }

  void CheckDuplicates() {
    struct Key {
      Triangle sorted;
      int triangle;
    };
    std::vector<Key> keys;
    keys.reserve(triangles_.size());
    for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
      if (!alive_[t]) continue;
      Triangle sorted = triangles_[t];
      std::sort(sorted.begin(), sorted.end());
      keys.push_back({sorted, t});
    }
    BucketSort(
        num_points(), [](const Key& key) { return key.sorted[0]; },
        [](const Key& a, const Key& b) {
          return a.sorted != b.sorted ? a.sorted < b.sorted
                                      : a.triangle < b.triangle;
        },
        &keys);
    // Strict mode names the duplicate that comes first in the file.
    int first_duplicate = -1, original = -1;
    for (size_t i = 1; i < keys.size(); ++i) {
      if (keys[i].sorted != keys[i - 1].sorted) continue;
      size_t first = i - 1;
      while (first > 0 && keys[first - 1].sorted == keys[i].sorted) --first;
      if (repair_) {
        Offend(keys[i].triangle, &report_.duplicate_faces, "");
      } else if (first_duplicate < 0 || keys[i].triangle < first_duplicate) {
        first_duplicate = keys[i].triangle;
        original = keys[first].triangle;
      }
    }
    if (first_duplicate >= 0) {
      Offend(first_duplicate, &report_.duplicate_faces,
             "duplicates " + DescribeFace(soup_, source_[original]) +
                 " (the same three vertices)");
    }
  }

  // Non-manifold edges, then the orientation.
  void CheckEdges() {
    const std::vector<Halfedge>& halfedges = Halfedges();
    int worst_triangle = -1;
    std::string worst_message;
    auto offend_first = [&](int triangle, const std::string& message) {
      if (worst_triangle < 0 || triangle < worst_triangle) {
        worst_triangle = triangle;
        worst_message = message;
      }
    };
    ForEachEdge(halfedges, [&](size_t begin, size_t end) {
      if (end - begin <= 2) return;
      const Halfedge& h = halfedges[begin];
      for (size_t i = begin + 2; i < end; ++i) {
        if (repair_) {
          Offend(halfedges[i].triangle, &report_.non_manifold_edge_faces, "");
        } else {
          offend_first(halfedges[i].triangle,
                       "non-manifold edge (" + std::to_string(h.from) + ", " +
                           std::to_string(h.to) + "): it is shared by " +
                           std::to_string(end - begin) + " faces");
        }
      }
    });
    if (worst_triangle >= 0) {
      Offend(worst_triangle, &report_.non_manifold_edge_faces, worst_message);
    }
    // Orientation: an orientable mesh is re-oriented (the minority of each
    // component flipped to agree with the rest), and one that cannot be
    // oriented is kept as it came: W needs no orientation.
    OrientComponents();
  }

  // Flips faces into agreement, component by component across manifold
  // edges: each component's faces are 2-coloured by "flipped or not"; a
  // component where that fails (a Moebius band, a Klein bottle) is left as
  // it came and counted as non-orientable.  Of the two consistent
  // orientations, the one that flips fewer faces wins.
  void OrientComponents() {
    const std::vector<Halfedge>& halfedges = Halfedges();
    const int n = static_cast<int>(triangles_.size());
    // Neighbours across manifold edges, and whether they agree.
    std::vector<std::vector<std::pair<int, bool>>> neighbours(n);
    ForEachEdge(halfedges, [&](size_t begin, size_t end) {
      if (end - begin != 2) return;
      const int a = halfedges[begin].triangle,
                b = halfedges[begin + 1].triangle;
      const bool agree = OrientationsAgree(triangles_[a], triangles_[b]);
      neighbours[a].push_back({b, agree});
      neighbours[b].push_back({a, agree});
    });
    std::vector<signed char> flip(n, -1);  // -1: not reached yet
    std::vector<int> component;
    int non_orientable = 0;
    for (int seed = 0; seed < n; ++seed) {
      if (!alive_[seed] || flip[seed] >= 0) continue;
      flip[seed] = 0;
      component.assign(1, seed);
      bool orientable = true;
      for (size_t q = 0; q < component.size(); ++q) {
        const int t = component[q];
        for (const auto& [u, agree] : neighbours[t]) {
          if (!alive_[u]) continue;
          const signed char wanted = agree ? flip[t] : !flip[t];
          if (flip[u] < 0) {
            flip[u] = wanted;
            component.push_back(u);
          } else if (flip[u] != wanted) {
            orientable = false;
          }
        }
      }
      if (!orientable) {
        ++non_orientable;
        continue;
      }
      const int flips = static_cast<int>(std::count_if(
          component.begin(), component.end(), [&](int t) { return flip[t]; }));
      const bool invert = 2 * flips > static_cast<int>(component.size());
      for (int t : component) {
        if (flip[t] != invert) {
          std::swap(triangles_[t][1], triangles_[t][2]);
          halfedges_current_ = false;
          ++report_.flipped_faces;
        }
      }
    }
    // A repair runs this pass again after each round of removals.
    report_.non_orientable_components = non_orientable;
  }

  // True when a and b, sharing an edge, run through it in opposite directions.
  static bool OrientationsAgree(const Triangle& a, const Triangle& b) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (a[i] == b[j] && a[(i + 1) % 3] == b[(j + 1) % 3]) return false;
      }
    }
    return true;
  }

  // The corners at a vertex are joined across each edge two faces share;
  // more than one group of corners means the faces there form several fans.
  void CheckVertexFans() {
    const std::vector<Halfedge>& halfedges = Halfedges();
    const int n = static_cast<int>(triangles_.size());
    UnionFind corners(3 * n);
    ForEachEdge(halfedges, [&](size_t begin, size_t end) {
      if (end - begin != 2) return;
      const int t0 = halfedges[begin].triangle,
                t1 = halfedges[begin + 1].triangle;
      for (int vertex : {halfedges[begin].from, halfedges[begin].to}) {
        corners.Union(3 * t0 + CornerOf(triangles_[t0], vertex),
                      3 * t1 + CornerOf(triangles_[t1], vertex));
      }
    });
    // (vertex, fan root, triangle) for every live corner.
    std::vector<std::array<int, 3>> fans;
    fans.reserve(3 * n);
    for (int t = 0; t < n; ++t) {
      if (!alive_[t]) continue;
      for (int c = 0; c < 3; ++c) {
        fans.push_back({triangles_[t][c], corners.Find(3 * t + c), t});
      }
    }
    BucketSort(
        num_points(), [](const std::array<int, 3>& fan) { return fan[0]; },
        [](const std::array<int, 3>& a, const std::array<int, 3>& b) {
          return a < b;
        },
        &fans);
    size_t begin = 0;
    while (begin < fans.size()) {
      size_t end = begin;
      while (end < fans.size() && fans[end][0] == fans[begin][0]) ++end;
      // Count corners per fan at this vertex.
      std::vector<std::pair<int, int>> sizes;  // (corners, root)
      for (size_t i = begin; i < end;) {
        size_t j = i;
        while (j < end && fans[j][1] == fans[i][1]) ++j;
        sizes.push_back({static_cast<int>(j - i), fans[i][1]});
        i = j;
      }
      if (sizes.size() > 1) {
        const int vertex = fans[begin][0];
        if (!repair_) {
          throw InputError(path_ + ": " + DescribeVertex(soup_, vertex) +
                           ": non-manifold vertex: its faces form " +
                           std::to_string(sizes.size()) + " separate fans");
        }
        const int keep = std::max_element(sizes.begin(), sizes.end())->second;
        for (size_t i = begin; i < end; ++i) {
          if (fans[i][1] != keep) {
            Offend(fans[i][2], &report_.non_manifold_vertex_faces, "");
          }
        }
      }
      begin = end;
    }
  }

  void KeepLargestComponent() {
    const int n = static_cast<int>(triangles_.size());
    UnionFind components(n);
    const std::vector<Halfedge>& halfedges = Halfedges();
    ForEachEdge(halfedges, [&](size_t begin, size_t end) {
      for (size_t i = begin + 1; i < end; ++i) {
        components.Union(halfedges[begin].triangle, halfedges[i].triangle);
      }
    });
    std::vector<int> size(n, 0);
    for (int t = 0; t < n; ++t) {
      if (alive_[t]) ++size[components.Find(t)];
    }
    const int largest = static_cast<int>(
        std::max_element(size.begin(), size.end()) - size.begin());
    for (int t = 0; t < n; ++t) {
      if (alive_[t] && components.Find(t) != largest) {
        Offend(t, &report_.other_component_faces, "");
      }
    }
  }

  TriangleMesh Compact() {
    const int num_points = static_cast<int>(soup_.points.size());
    std::vector<int> new_index(num_points, -1);
    int num_used = 0;
    int num_alive = 0;
    for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
      if (!alive_[t]) continue;
      ++num_alive;
      for (int v : triangles_[t]) {
        if (new_index[v] < 0) new_index[v] = num_used++;
      }
    }
    // Keep the file's vertex order: renumber in increasing file index.
    num_used = 0;
    for (int v = 0; v < num_points; ++v) {
      if (new_index[v] >= 0) new_index[v] = num_used++;
    }
    report_.unreferenced_vertices = num_points - num_used;

    TriangleMesh mesh;
    mesh.positions.resize(3, num_used);
    for (int v = 0; v < num_points; ++v) {
      if (new_index[v] >= 0) mesh.positions.col(new_index[v]) = soup_.points[v];
    }
    mesh.triangles.resize(3, num_alive);
    mesh.file_vertex.resize(num_used);
    for (int v = 0; v < num_points; ++v) {
      if (new_index[v] >= 0) mesh.file_vertex[new_index[v]] = v;
    }
    mesh.file_face.reserve(num_alive);
    int f = 0;
    for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
      if (!alive_[t]) continue;
      mesh.file_face.push_back(source_[t]);
      for (int c = 0; c < 3; ++c)
        mesh.triangles(c, f) = new_index[triangles_[t][c]];
      ++f;
    }
    for (const auto& [name, values] : soup_.vertex_properties) {
      if (static_cast<int>(values.size()) != num_points) continue;
      Eigen::VectorXd compact(num_used);
      for (int v = 0; v < num_points; ++v) {
        if (new_index[v] >= 0) compact[new_index[v]] = values[v];
      }
      mesh.vertex_properties[name] = compact;
    }
    return mesh;
  }

  const PolygonSoup& soup_;
  const std::string& path_;
  const bool repair_;
  MeshRepairReport& report_;
  std::vector<Triangle> triangles_;
  std::vector<int> source_;  // polygon of each triangle
  std::vector<char> alive_;
  std::vector<Halfedge> halfedges_;
  bool halfedges_current_ = false;
};

}  // namespace

std::string MeshRepairReport::Summary() const {
  std::string text = "removed " + std::to_string(removed_faces()) + " faces";
  std::vector<std::string> parts;
  auto add = [&](int count, const char* what) {
    if (count > 0) parts.push_back(std::to_string(count) + " " + what);
  };
  add(faces_with_bad_vertices, "with bad vertices");
  add(degenerate_faces, "degenerate");
  add(duplicate_faces, "duplicate");
  add(non_manifold_edge_faces, "at non-manifold edges");
  add(non_manifold_vertex_faces, "at non-manifold vertices");
  add(other_component_faces, "in smaller components");
  if (!parts.empty()) {
    text += " (";
    for (size_t i = 0; i < parts.size(); ++i)
      text += (i ? ", " : "") + parts[i];
    text += ")";
  }
  text += ", flipped " + std::to_string(flipped_faces) + " faces, dropped " +
          std::to_string(unreferenced_vertices) + " unreferenced vertices";
  if (non_orientable_components > 0)
    text += "; " + std::to_string(non_orientable_components) +
            " non-orientable components kept as they came";
  return text;
}

TriangleMesh BuildTriangleMesh(const PolygonSoup& soup, const std::string& path,
                               const MeshRepairOptions& options,
                               MeshRepairReport* report) {
  MeshRepairReport local;
  Validator validator(soup, path, options, report ? report : &local);
  return validator.Run();
}

TriangleMesh CheckTriangleMesh(const TriangleMesh& mesh,
                               const std::string& name,
                               MeshRepairReport* report) {
  // A file's unreferenced vertices are dropped when it is read; a mesh made
  // in memory must not have any (its rings would be empty).
  std::vector<char> used(mesh.num_vertices(), 0);
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles(c, t);
      if (v >= 0 && v < mesh.num_vertices()) used[v] = 1;
    }
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!used[v]) {
      throw InputError(name + ": vertex " + std::to_string(v) +
                       " is used by no triangle");
    }
  }
  PolygonSoup soup;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    soup.AddPoint(mesh.positions.col(v), 0);
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    soup.AddPolygon(
        {mesh.triangles(0, t), mesh.triangles(1, t), mesh.triangles(2, t)}, 0);
  }
  return BuildTriangleMesh(soup, name, {}, report);
}

}  // namespace willmore
