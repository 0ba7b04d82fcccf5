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

// A halfedge is an index h = 3 t + c: triangle t runs from its corner c to
// corner c + 1.  4 bytes, where the edge and its ends spelled out took 16
// (a million-vertex mesh has 6 million halfedges).
int TriangleOf(int h) { return h / 3; }
int FromOf(const std::vector<Triangle>& triangles, int h) {
  return triangles[h / 3][h % 3];
}
int ToOf(const std::vector<Triangle>& triangles, int h) {
  return triangles[h / 3][(h % 3 + 1) % 3];
}

uint64_t EdgeKey(int a, int b) {
  const uint64_t lo = static_cast<uint32_t>(std::min(a, b));
  const uint64_t hi = static_cast<uint32_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// The items that for_each(emit) emits, sorted by `less`, a strict total
// order that `bucket` (an index in [0, num_buckets)) refines: items in a
// lower bucket come first.  for_each is called twice, to count each
// bucket's items and to place them, so that they are stored once (at a
// million vertices they take up to 96 MB, and a second copy cost more in
// page faults than the sorting); then each bucket, a vertex's few items,
// is sorted.  Linear in the items when the buckets are small (a comparison
// sort of the whole took a third of loading a 655k-vertex mesh).
template <typename T, typename ForEach, typename Bucket, typename Less>
std::vector<T> BucketSorted(int num_buckets, ForEach for_each, Bucket bucket,
                            Less less) {
  std::vector<int> start(num_buckets + 1, 0);
  for_each([&](const T& item) { ++start[bucket(item) + 1]; });
  for (int b = 0; b < num_buckets; ++b) start[b + 1] += start[b];
  std::vector<T> sorted(start[num_buckets]);
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for_each([&](const T& item) { sorted[next[bucket(item)]++] = item; });
  }
  for (int b = 0; b < num_buckets; ++b) {
    if (start[b + 1] - start[b] <= 1) continue;
    const auto begin = sorted.begin() + start[b];
    const auto end = sorted.begin() + start[b + 1];
    if (end - begin > 32) {
      std::sort(begin, end, less);
      continue;
    }
    for (auto i = begin + 1; i < end; ++i) {  // insertion sort
      const T item = *i;
      auto j = i;
      for (; j > begin && less(item, *(j - 1)); --j) *j = *(j - 1);
      *j = item;
    }
  }
  return sorted;
}

// (min vertex, max vertex) of halfedge h's edge, packed.
uint64_t KeyOf(const std::vector<Triangle>& triangles, int h) {
  return EdgeKey(FromOf(triangles, h), ToOf(triangles, h));
}

// Halfedges of the live triangles, grouped by undirected edge, each group
// sorted by triangle index.  Valid until a triangle flips.
std::vector<int> SortedHalfedges(const std::vector<Triangle>& triangles,
                                 const std::vector<char>& alive,
                                 int num_vertices) {
  return BucketSorted<int>(
      num_vertices,
      [&](auto emit) {
        for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
          if (!alive[t]) continue;
          for (int c = 0; c < 3; ++c) emit(3 * t + c);
        }
      },
      [&](int h) { return std::min(FromOf(triangles, h), ToOf(triangles, h)); },
      [&](int x, int y) {
        const uint64_t kx = KeyOf(triangles, x), ky = KeyOf(triangles, y);
        return kx != ky ? kx < ky : x < y;
      });
}

// Calls visit(begin, end) for each group of halfedges on one edge.
template <typename Visit>
void ForEachEdge(const std::vector<Triangle>& triangles,
                 const std::vector<int>& halfedges, Visit visit) {
  size_t begin = 0;
  while (begin < halfedges.size()) {
    const uint64_t key = KeyOf(triangles, halfedges[begin]);
    size_t end = begin + 1;
    while (end < halfedges.size() && KeyOf(triangles, halfedges[end]) == key)
      ++end;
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
  // With `disposable` (the soup itself, given up by the caller), its
  // polygons are released once triangulated.
  Validator(const PolygonSoup& soup, const std::string& path,
            const MeshRepairOptions& options, MeshRepairReport* report,
            PolygonSoup* disposable = nullptr)
      : soup_(soup),
        path_(path),
        repair_(options.repair),
        report_(*report),
        disposable_(disposable) {}

  TriangleMesh Run() {
    if (soup_.num_polygons() == 0) {
      throw InputError(path_ + ": empty mesh: the file has no faces");
    }
    CheckPolygonsAndTriangulate();
    if (disposable_ != nullptr) {
      std::vector<long long>().swap(disposable_->corners);
      std::vector<size_t>{0}.swap(disposable_->polygon_start);
    }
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
  const std::vector<int>& Halfedges() {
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
    const size_t num_polygons = soup_.num_polygons();
    triangles_.reserve(soup_.corners.size() - 2 * num_polygons);
    source_.reserve(soup_.corners.size() - 2 * num_polygons);
    std::vector<long long> sorted;  // reused from polygon to polygon
    for (size_t p = 0; p < num_polygons; ++p) {
      const long long* polygon = soup_.polygon(p);
      const size_t size = soup_.polygon_size(p);
      bool usable = true;
      for (size_t c = 0; c < size; ++c) {
        const long long index = polygon[c];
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
      sorted.assign(polygon, polygon + size);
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
      for (size_t i = 1; i + 1 < size; ++i) {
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
    const std::vector<Key> keys = BucketSorted<Key>(
        num_points(),
        [&](auto emit) {
          for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
            if (!alive_[t]) continue;
            Triangle sorted = triangles_[t];
            std::sort(sorted.begin(), sorted.end());
            emit(Key{sorted, t});
          }
        },
        [](const Key& key) { return key.sorted[0]; },
        [](const Key& a, const Key& b) {
          return a.sorted != b.sorted ? a.sorted < b.sorted
                                      : a.triangle < b.triangle;
        });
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
    const std::vector<int>& halfedges = Halfedges();
    int worst_triangle = -1;
    std::string worst_message;
    auto offend_first = [&](int triangle, const std::string& message) {
      if (worst_triangle < 0 || triangle < worst_triangle) {
        worst_triangle = triangle;
        worst_message = message;
      }
    };
    ForEachEdge(triangles_, halfedges, [&](size_t begin, size_t end) {
      if (end - begin <= 2) return;
      const int h = halfedges[begin];
      for (size_t i = begin + 2; i < end; ++i) {
        if (repair_) {
          Offend(TriangleOf(halfedges[i]), &report_.non_manifold_edge_faces,
                 "");
        } else {
          offend_first(TriangleOf(halfedges[i]),
                       "non-manifold edge (" +
                           std::to_string(FromOf(triangles_, h)) + ", " +
                           std::to_string(ToOf(triangles_, h)) +
                           "): it is shared by " + std::to_string(end - begin) +
                           " faces");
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
    const std::vector<int>& halfedges = Halfedges();
    const int n = static_cast<int>(triangles_.size());
    // Neighbours across manifold edges, and whether they agree: at most
    // three a triangle, kept in place as 2 t + agree, -1 for none (a
    // vector for each triangle cost more than the rest of this pass at a
    // million vertices).
    std::vector<std::array<int, 3>> neighbours(n, {-1, -1, -1});
    auto add = [&](int t, int u, bool agree) {
      int* slot = neighbours[t].data();
      while (*slot >= 0) ++slot;
      *slot = 2 * u + agree;
    };
    ForEachEdge(triangles_, halfedges, [&](size_t begin, size_t end) {
      if (end - begin != 2) return;
      const int a = TriangleOf(halfedges[begin]),
                b = TriangleOf(halfedges[begin + 1]);
      const bool agree = OrientationsAgree(triangles_[a], triangles_[b]);
      add(a, b, agree);
      add(b, a, agree);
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
        for (const int neighbour : neighbours[t]) {
          if (neighbour < 0) break;
          const int u = neighbour / 2;
          const bool agree = neighbour % 2;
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
    const std::vector<int>& halfedges = Halfedges();
    const int n = static_cast<int>(triangles_.size());
    UnionFind corners(3 * n);
    ForEachEdge(triangles_, halfedges, [&](size_t begin, size_t end) {
      if (end - begin != 2) return;
      const int t0 = TriangleOf(halfedges[begin]),
                t1 = TriangleOf(halfedges[begin + 1]);
      for (int vertex : {FromOf(triangles_, halfedges[begin]),
                         ToOf(triangles_, halfedges[begin])}) {
        corners.Union(3 * t0 + CornerOf(triangles_[t0], vertex),
                      3 * t1 + CornerOf(triangles_[t1], vertex));
      }
    });
    // Every fan at a vertex has one root corner, so a vertex's fans are
    // its root corners: counted without sorting the corners (sorting 3
    // million of them was a sixth of loading a million-vertex mesh).
    std::vector<int> num_fans(num_points(), 0);
    for (int t = 0; t < n; ++t) {
      if (!alive_[t]) continue;
      for (int c = 0; c < 3; ++c)
        num_fans[triangles_[t][c]] += corners.Find(3 * t + c) == 3 * t + c;
    }
    const int first_pinched =
        static_cast<int>(std::find_if(num_fans.begin(), num_fans.end(),
                                      [](int fans) { return fans > 1; }) -
                         num_fans.begin());
    if (first_pinched == num_points()) return;
    if (!repair_) {
      throw InputError(path_ + ": " + DescribeVertex(soup_, first_pinched) +
                       ": non-manifold vertex: its faces form " +
                       std::to_string(num_fans[first_pinched]) +
                       " separate fans");
    }
    // Repair: at each such vertex keep the fan with the most corners (the
    // first in corner order among equals) and drop the others' faces.
    std::vector<int> fan_size(3 * n, 0);
    for (int t = 0; t < n; ++t) {
      if (!alive_[t]) continue;
      for (int c = 0; c < 3; ++c) {
        if (num_fans[triangles_[t][c]] > 1) ++fan_size[corners.Find(3 * t + c)];
      }
    }
    std::vector<int> kept(num_points(), -1);  // the kept fan's root
    for (int corner = 0; corner < 3 * n; ++corner) {
      if (fan_size[corner] == 0) continue;  // not a root of such a fan
      const int vertex = triangles_[corner / 3][corner % 3];
      if (kept[vertex] < 0 || fan_size[corner] > fan_size[kept[vertex]])
        kept[vertex] = corner;
    }
    for (int t = 0; t < n; ++t) {
      if (!alive_[t]) continue;
      for (int c = 0; c < 3; ++c) {
        const int vertex = triangles_[t][c];
        if (num_fans[vertex] > 1 && corners.Find(3 * t + c) != kept[vertex])
          Offend(t, &report_.non_manifold_vertex_faces, "");
      }
    }
  }

  void KeepLargestComponent() {
    const int n = static_cast<int>(triangles_.size());
    UnionFind components(n);
    const std::vector<int>& halfedges = Halfedges();
    ForEachEdge(triangles_, halfedges, [&](size_t begin, size_t end) {
      for (size_t i = begin + 1; i < end; ++i) {
        components.Union(TriangleOf(halfedges[begin]),
                         TriangleOf(halfedges[i]));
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
  PolygonSoup* disposable_;
  std::vector<Triangle> triangles_;
  std::vector<int> source_;  // polygon of each triangle
  std::vector<char> alive_;
  std::vector<int> halfedges_;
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

TriangleMesh BuildTriangleMesh(PolygonSoup&& soup, const std::string& path,
                               const MeshRepairOptions& options,
                               MeshRepairReport* report) {
  MeshRepairReport local;
  Validator validator(soup, path, options, report ? report : &local, &soup);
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
    for (int c = 0; c < 3; ++c) soup.AddCorner(mesh.triangles(c, t));
    soup.EndPolygon(0);
  }
  return BuildTriangleMesh(soup, name, {}, report);
}

}  // namespace willmore
