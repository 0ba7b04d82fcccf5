#include "willmore/hole_filling.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace willmore {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t UndirectedKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

std::uint64_t DirectedKey(int from, int to) {
  return (static_cast<std::uint64_t>(from) << 32) |
         static_cast<std::uint32_t>(to);
}

// The unit normal of (a, b, c), or zero for a degenerate triangle.
Eigen::Vector3d UnitNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

// Liepa's weight of a (partial) triangulation: the largest dihedral angle,
// then the area, compared lexicographically.
struct Weight {
  double angle = std::numeric_limits<double>::infinity();
  double area = std::numeric_limits<double>::infinity();
  bool operator<(const Weight& other) const {
    // Angles within 1e-12 count as equal so that roundoff does not hide a
    // smaller area.
    if (std::abs(angle - other.angle) > 1e-12) return angle < other.angle;
    return area < other.area;
  }
};

struct PolygonSolution {
  // Triangles as loop indices (v_j, v_m, v_i), oriented like the mesh.
  std::vector<std::array<int, 3>> triangles;
  double largest_dihedral = 0;
  bool ok = false;
};

// Liepa's O(n^3) dynamic programme over the polygon `loop` (indices into
// `points`; consecutive entries are polygon edges, the last closing back to
// the first).  outside[loop[s]] is the normal of the surface across edge
// (loop[s], loop[s + 1]) for s < n - 1; `closing` the one across
// (loop[n - 1], loop[0]); zero where unknown.
PolygonSolution SolvePolygon(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<int>& loop,
                             const std::vector<Eigen::Vector3d>& outside,
                             const Eigen::Vector3d& closing,
                             const std::function<bool(int, int)>& forbidden) {
  const int n = static_cast<int>(loop.size());
  auto p = [&](int s) -> const Eigen::Vector3d& { return points[loop[s]]; };
  // The patch triangle over indices i < m < j runs (v_j, v_m, v_i): it
  // contains v[i+1] -> v[i] when m = i + 1, the reverse of the boundary
  // edge, so it is oriented like the mesh.
  auto normal = [&](int i, int m, int j) {
    return UnitNormal(p(j), p(m), p(i));
  };
  std::vector<Weight> weight(static_cast<size_t>(n) * n);
  std::vector<int> best(static_cast<size_t>(n) * n, -1);
  // Normal of the triangle sitting on chord (i, j) in the best partial
  // triangulation, or of the surface across a polygon edge (zero where
  // unknown), kept as each chord is solved.
  std::vector<Eigen::Vector3d> chord_normal(static_cast<size_t>(n) * n,
                                            Eigen::Vector3d::Zero());
  auto W = [&](int i, int j) -> Weight& { return weight[i * n + j]; };
  auto B = [&](int i, int j) -> int& { return best[i * n + j]; };
  auto N = [&](int i, int j) -> Eigen::Vector3d& {
    return chord_normal[i * n + j];
  };
  for (int i = 0; i + 1 < n; ++i) {
    W(i, i + 1) = Weight{0, 0};
    N(i, i + 1) = outside[loop[i]];
  }
  // The cosine of the angle between unit normals nt and other: 1 where
  // other is unknown (AngleAcross's 0), -1 where nt is degenerate (pi).
  auto cos_across = [](const Eigen::Vector3d& nt,
                       const Eigen::Vector3d& other) {
    if (other.isZero()) return 1.0;
    if (nt.isZero()) return -1.0;
    return std::clamp(nt.dot(other), -1.0, 1.0);
  };
  for (int gap = 2; gap < n; ++gap) {
    for (int i = 0; i + gap < n; ++i) {
      const int j = i + gap;
      if (j - i < n - 1 && forbidden(loop[i], loop[j])) continue;
      Weight best_weight;
      int best_m = -1;
      for (int m = i + 1; m < j; ++m) {
        const Weight& left = W(i, m);
        const Weight& right = W(m, j);
        if (!std::isfinite(left.angle) || !std::isfinite(right.angle)) continue;
        // The candidate's angle is at least its parts': where that already
        // loses to the best so far, its own triangle need not be looked at.
        const double parts = std::max(left.angle, right.angle);
        if (parts > best_weight.angle + 1e-12) continue;
        const Eigen::Vector3d nt = normal(i, m, j);
        // The largest of the angles across its edges, from the smallest
        // cosine (one acos per candidate).
        double cos_min =
            std::min(cos_across(nt, N(i, m)), cos_across(nt, N(m, j)));
        if (i == 0 && j == n - 1)
          cos_min = std::min(cos_min, cos_across(nt, closing));
        const double angle = std::max(parts, std::acos(cos_min));
        const double area = 0.5 * (p(m) - p(i)).cross(p(j) - p(i)).norm();
        const Weight candidate{angle, left.area + right.area + area};
        if (candidate < best_weight) {
          best_weight = candidate;
          best_m = m;
        }
      }
      W(i, j) = best_weight;
      B(i, j) = best_m;
      if (best_m >= 0) N(i, j) = normal(i, best_m, j);
    }
  }
  PolygonSolution solution;
  if (B(0, n - 1) < 0) return solution;
  solution.ok = true;
  solution.largest_dihedral = W(0, n - 1).angle;
  std::vector<std::pair<int, int>> stack = {{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int m = B(i, j);
    solution.triangles.push_back({loop[j], loop[m], loop[i]});
    stack.emplace_back(i, m);
    stack.emplace_back(m, j);
  }
  return solution;
}

// Loops longer than this are split by a chord before the programme runs:
// its O(n^3) time becomes O(n k^2) (a 1285-edge scan border took most of a
// minute; docs/restoration.md has the times now).
constexpr int kLargestDirectLoop = 60;

// SolvePolygon, after splitting a long polygon by its shortest chord that
// leaves at least a third of it on either side: the first part is solved
// with the chord's far side unknown, then the second with the first part's
// triangle across the chord as its surroundings.  Falls back to the whole
// programme when a split part cannot be triangulated.
PolygonSolution TriangulatePolygonSplit(
    const std::vector<Eigen::Vector3d>& points, const std::vector<int>& loop,
    const std::vector<Eigen::Vector3d>& outside, const Eigen::Vector3d& closing,
    const std::function<bool(int, int)>& forbidden) {
  const int n = static_cast<int>(loop.size());
  if (n <= kLargestDirectLoop) {
    return SolvePolygon(points, loop, outside, closing, forbidden);
  }
  int best_a = -1, best_b = -1;
  double shortest = std::numeric_limits<double>::infinity();
  for (int a = 0; a < n; ++a) {
    for (int gap = (n + 2) / 3; gap <= n - (n + 2) / 3; ++gap) {
      const int b = a + gap;
      if (b >= n) break;
      if (forbidden(loop[a], loop[b])) continue;
      const double length = (points[loop[a]] - points[loop[b]]).norm();
      if (length > 0 && length < shortest) {
        shortest = length;
        best_a = a;
        best_b = b;
      }
    }
  }
  if (best_a < 0)
    return SolvePolygon(points, loop, outside, closing, forbidden);
  // First part: loop[a], ..., loop[b], closed by the chord b -> a.
  std::vector<int> first(loop.begin() + best_a, loop.begin() + best_b + 1);
  PolygonSolution a = TriangulatePolygonSplit(
      points, first, outside, Eigen::Vector3d::Zero(), forbidden);
  if (!a.ok) return SolvePolygon(points, loop, outside, closing, forbidden);
  // The triangle of the first part on the chord: its normal is the far
  // side of the second part's closing edge.
  Eigen::Vector3d across = Eigen::Vector3d::Zero();
  const int u = loop[best_a], w = loop[best_b];
  for (const auto& t : a.triangles) {
    const bool has_u = t[0] == u || t[1] == u || t[2] == u;
    const bool has_w = t[0] == w || t[1] == w || t[2] == w;
    if (has_u && has_w) {
      across = UnitNormal(points[t[0]], points[t[1]], points[t[2]]);
      break;
    }
  }
  // Second part: loop[b], ..., loop[n - 1], loop[0], ..., loop[a], closed by
  // the chord a -> b; its last edge before that runs into loop[a] and keeps
  // the whole loop's closing edge when a = 0.
  std::vector<int> second(loop.begin() + best_b, loop.end());
  second.insert(second.end(), loop.begin(), loop.begin() + best_a + 1);
  // The closing edge (loop[n - 1], loop[0]) is an edge inside `second`.
  std::vector<Eigen::Vector3d> second_outside = outside;
  second_outside[loop[n - 1]] = closing;
  PolygonSolution b = TriangulatePolygonSplit(points, second, second_outside,
                                              across, forbidden);
  if (!b.ok) return SolvePolygon(points, loop, outside, closing, forbidden);
  a.triangles.insert(a.triangles.end(), b.triangles.begin(), b.triangles.end());
  a.largest_dihedral = std::max(a.largest_dihedral, b.largest_dihedral);
  return a;
}

PolygonSolution TriangulatePolygon(
    const std::vector<Eigen::Vector3d>& points, const std::vector<int>& loop,
    const std::vector<Eigen::Vector3d>& outside,
    const std::function<bool(int, int)>& forbidden) {
  const int n = static_cast<int>(loop.size());
  // outside[s] is across (s, s + 1); the last one closes the loop.
  return TriangulatePolygonSplit(points, loop, outside, outside[loop[n - 1]],
                                 forbidden);
}

}  // namespace

namespace {

// The mesh vertex opposite each boundary edge from -> to, by DirectedKey.
std::unordered_map<std::uint64_t, int> OppositeOfBoundaryEdges(
    const MeshTopology& topology) {
  std::unordered_map<std::uint64_t, int> opposite_of_edge;
  opposite_of_edge.reserve(topology.boundary_edges.size());
  for (const BoundaryEdge& e : topology.boundary_edges) {
    opposite_of_edge[DirectedKey(e.from, e.to)] = e.opposite;
  }
  return opposite_of_edge;
}

// The loop's positions that hold the same point as an earlier one: a hole
// cut through a vertex leaves two copies of it on its loop, as in
// elephant-with-holes.off.  first_copy[s] is the first position with p(s)'s
// coordinates (s itself for a point met once).
std::vector<int> FirstCopies(const std::vector<Eigen::Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> first_copy(n);
  std::unordered_map<std::uint64_t, std::vector<int>> by_position;
  for (int s = 0; s < n; ++s) {
    std::uint64_t hash = 1469598103934665603ull;
    for (int c = 0; c < 3; ++c) {
      std::uint64_t bits;
      std::memcpy(&bits, &points[s][c], sizeof(bits));
      hash = (hash ^ bits) * 1099511628211ull;
    }
    std::vector<int>& group = by_position[hash];
    first_copy[s] = s;
    for (int t : group) {
      if (points[t] == points[s]) {
        first_copy[s] = t;
        break;
      }
    }
    if (first_copy[s] == s) group.push_back(s);
  }
  return first_copy;
}

// A loop that passes more than once through one point (its copies c_1, ...,
// c_k), triangulated as the copies welded into one vertex: the closed walk
// splits at every repeated point into simple cycles, each triangulated on
// its own, so that no chord joins two copies (a zero-length edge) and no
// triangle folds back over a pinch.  The triangles are in loop positions,
// each copy replaced by first_copy.  Returns false, leaving the loop to the
// unwelded triangulation, where the welded surface would not be a manifold:
// a cycle that cannot be triangulated, an edge that would get other than two
// triangles, or copies whose corners do not close into one fan.
bool TriangulatePinchedLoop(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<Eigen::Vector3d>& outside_normal,
                            const std::vector<int>& first_copy,
                            const std::vector<std::array<int, 2>>& mesh_edges,
                            std::vector<std::array<int, 3>>* triangles,
                            double* largest_dihedral) {
  const int n = static_cast<int>(points.size());
  for (int s = 0; s < n; ++s) {
    if (first_copy[s] == first_copy[(s + 1) % n]) return false;  // no length
  }
  // The walk as a stack of corners, popped into a cycle whenever it comes
  // back to a point already on the stack.  A corner joins the edge into it
  // (arriving at copy `in`) to the edge out of it (leaving copy `out`).
  struct Corner {
    int in, out;
  };
  std::vector<Corner> stack;
  std::vector<int> depth(n, -1);  // by first copy: the point's stack index
  std::vector<std::vector<Corner>> cycles;
  for (int s = 0; s < n; ++s) {
    const int point = first_copy[s];
    if (depth[point] < 0) {
      depth[point] = static_cast<int>(stack.size());
      stack.push_back({s, s});
      continue;
    }
    const int k = depth[point];
    std::vector<Corner> cycle(stack.begin() + k, stack.end());
    cycle[0].in = s;  // the cycle closes into this copy
    for (size_t e = k + 1; e < stack.size(); ++e)
      depth[first_copy[stack[e].in]] = -1;
    stack.resize(k + 1);
    stack[k].out = s;  // the walk goes on from this copy
    cycles.push_back(std::move(cycle));
  }
  cycles.push_back(stack);
  // Around each repeated point, the walk's corners and the mesh's fans at
  // the copies (each from its out edge round to its in edge) must close into
  // one disk: the map in-copy -> out-copy is one cycle over all the copies.
  std::unordered_map<int, int> out_of_in;
  std::unordered_map<int, int> copies;  // by first copy, of repeated points
  {
    std::vector<int> count(n, 0);
    for (int s = 0; s < n; ++s) ++count[first_copy[s]];
    for (int s = 0; s < n; ++s) {
      if (count[s] > 1) copies[s] = count[s];
    }
  }
  for (const auto& cycle : cycles) {
    for (const Corner& corner : cycle) {
      if (copies.count(first_copy[corner.in]))
        out_of_in[corner.in] = corner.out;
    }
  }
  for (const auto& [point, count] : copies) {
    int copy = point, steps = 0;
    do {
      const auto it = out_of_in.find(copy);
      if (it == out_of_in.end()) return false;
      copy = it->second;
      ++steps;
    } while (copy != point && steps <= count);
    if (copy != point || steps != count) return false;
  }
  // Edges by welded end points: the mesh's (loop edges among them) are
  // taken, and each cycle's chords are taken for the cycles after it.
  std::unordered_map<std::uint64_t, int> faces_at_edge;
  std::unordered_set<std::uint64_t> taken;
  for (const auto& [s, t] : mesh_edges)
    taken.insert(UndirectedKey(first_copy[s], first_copy[t]));
  for (int s = 0; s < n; ++s)
    ++faces_at_edge[UndirectedKey(first_copy[s], first_copy[(s + 1) % n])];
  triangles->clear();
  *largest_dihedral = 0;
  for (const auto& cycle : cycles) {
    const int m = static_cast<int>(cycle.size());
    if (m < 3) continue;  // two edges that weld into one: no triangle
    std::vector<Eigen::Vector3d> cycle_points(m), cycle_outside(m);
    std::vector<int> local(m);
    for (int c = 0; c < m; ++c) {
      cycle_points[c] = points[cycle[c].in];
      cycle_outside[c] = outside_normal[cycle[c].out];
      local[c] = c;
    }
    auto point_of = [&](int c) { return first_copy[cycle[c].in]; };
    PolygonSolution solution = TriangulatePolygon(
        cycle_points, local, cycle_outside, [&](int a, int b) {
          return taken.count(UndirectedKey(point_of(a), point_of(b))) > 0;
        });
    if (!solution.ok) return false;
    *largest_dihedral = std::max(*largest_dihedral, solution.largest_dihedral);
    // This cycle's edges are taken for the cycles after it (its own
    // programme is done with the set).
    for (const auto& t : solution.triangles) {
      triangles->push_back({point_of(t[0]), point_of(t[1]), point_of(t[2])});
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t edge =
            UndirectedKey(point_of(t[e]), point_of(t[(e + 1) % 3]));
        ++faces_at_edge[edge];
        taken.insert(edge);
      }
    }
  }
  for (const auto& [edge, count] : faces_at_edge) {
    if (count != 2) return false;
  }
  return true;
}

struct LoopTriangulation {
  std::vector<std::array<int, 3>> triangles;  // mesh vertices
  std::vector<std::array<int, 2>> welded;     // (copy, kept)
  double largest_dihedral = 0;
};

// TriangulateHole, with the map built once for all holes; with
// `weld_pinches`, a loop through repeated points is triangulated with their
// copies welded (TriangulatePinchedLoop) where that gives a manifold.
LoopTriangulation TriangulateHoleWith(
    const TriangleMesh& mesh, const MeshTopology& topology, int loop,
    const std::unordered_map<std::uint64_t, int>& opposite_of_edge,
    bool weld_pinches) {
  const std::vector<int>& v = topology.boundary_loops[loop];
  const int n = static_cast<int>(v.size());
  std::vector<Eigen::Vector3d> points(n);
  for (int s = 0; s < n; ++s) points[s] = mesh.positions.col(v[s]);
  std::vector<Eigen::Vector3d> outside_normal(n);
  for (int s = 0; s < n; ++s) {
    const int t = (s + 1) % n;
    const auto it = opposite_of_edge.find(DirectedKey(v[s], v[t]));
    if (it == opposite_of_edge.end()) {
      throw std::runtime_error("boundary loop " + std::to_string(loop) +
                               " does not follow its boundary edges");
    }
    outside_normal[s] =
        UnitNormal(points[s], points[t], mesh.positions.col(it->second));
  }
  // Existing edges between loop vertices, in loop positions.
  std::unordered_map<int, int> loop_index;
  for (int s = 0; s < n; ++s) loop_index[v[s]] = s;
  std::vector<std::array<int, 2>> mesh_edges;
  for (int s = 0; s < n; ++s) {
    const int vertex = v[s];
    for (int r = topology.ring_offsets[vertex];
         r < topology.ring_offsets[vertex + 1]; ++r) {
      const auto it = loop_index.find(topology.ring_neighbors[r]);
      if (it != loop_index.end() && s < it->second)
        mesh_edges.push_back({s, it->second});
    }
  }
  const std::vector<int> first_copy = FirstCopies(points);
  LoopTriangulation result;
  bool repeated = false;
  for (int s = 0; s < n; ++s) repeated |= first_copy[s] != s;
  if (weld_pinches && repeated) {
    std::vector<std::array<int, 3>> triangles;
    if (TriangulatePinchedLoop(points, outside_normal, first_copy, mesh_edges,
                               &triangles, &result.largest_dihedral)) {
      for (const auto& t : triangles)
        result.triangles.push_back({v[t[0]], v[t[1]], v[t[2]]});
      for (int s = 0; s < n; ++s) {
        if (first_copy[s] != s)
          result.welded.push_back({v[s], v[first_copy[s]]});
      }
      return result;
    }
  }
  // Unwelded: a chord along an existing edge would make that edge
  // non-manifold, and one between two copies of a point would have no
  // length.
  std::unordered_set<std::uint64_t> forbidden;
  for (const auto& [s, t] : mesh_edges) {
    if (t == (s + 1) % n || s == (t + 1) % n) continue;
    forbidden.insert(UndirectedKey(s, t));
  }
  {
    std::unordered_map<int, std::vector<int>> copies_of;
    for (int s = 0; s < n; ++s) {
      if (first_copy[s] == s) continue;
      std::vector<int>& earlier = copies_of[first_copy[s]];
      if (earlier.empty()) earlier.push_back(first_copy[s]);
      for (int u : earlier) forbidden.insert(UndirectedKey(u, s));
      earlier.push_back(s);
    }
  }
  std::vector<int> all(n);
  for (int s = 0; s < n; ++s) all[s] = s;
  PolygonSolution solution = TriangulatePolygon(
      points, all, outside_normal,
      [&](int s, int t) { return forbidden.count(UndirectedKey(s, t)) > 0; });
  if (!solution.ok) {
    throw std::runtime_error("hole " + std::to_string(loop) + " (" +
                             std::to_string(n) +
                             " edges) cannot be triangulated without "
                             "repeating an existing edge");
  }
  result.largest_dihedral = solution.largest_dihedral;
  result.triangles.reserve(solution.triangles.size());
  for (const auto& t : solution.triangles)
    result.triangles.push_back({v[t[0]], v[t[1]], v[t[2]]});
  return result;
}

}  // namespace

std::vector<std::array<int, 3>> TriangulateHole(const TriangleMesh& mesh,
                                                const MeshTopology& topology,
                                                int loop,
                                                double* largest_dihedral) {
  LoopTriangulation triangulation = TriangulateHoleWith(
      mesh, topology, loop, OppositeOfBoundaryEdges(topology), false);
  if (largest_dihedral) *largest_dihedral = triangulation.largest_dihedral;
  return std::move(triangulation.triangles);
}

std::vector<HolePatch> TriangulateHoles(const MeshTopology& topology,
                                        const std::vector<int>& loops,
                                        TriangleMesh* mesh, bool weld_pinches) {
  std::vector<HolePatch> patches;
  std::vector<std::array<int, 3>> added;
  const std::unordered_map<std::uint64_t, int> opposite_of_edge =
      OppositeOfBoundaryEdges(topology);
  std::unordered_map<int, int> kept_of_copy;
  for (int loop : loops) {
    HolePatch patch;
    patch.loop = loop;
    patch.boundary_edges =
        static_cast<int>(topology.boundary_loops[loop].size());
    LoopTriangulation triangulation = TriangulateHoleWith(
        *mesh, topology, loop, opposite_of_edge, weld_pinches);
    patch.largest_dihedral = triangulation.largest_dihedral;
    patch.welded = std::move(triangulation.welded);
    for (const auto& [copy, kept] : patch.welded) kept_of_copy[copy] = kept;
    patch.first_triangle =
        mesh->num_triangles() + static_cast<int>(added.size());
    patch.num_triangles = static_cast<int>(triangulation.triangles.size());
    added.insert(added.end(), triangulation.triangles.begin(),
                 triangulation.triangles.end());
    patches.push_back(std::move(patch));
  }
  const int old = mesh->num_triangles();
  // The mesh's own triangles at a welded copy now use the kept vertex; the
  // copy is left without a triangle (RemoveWeldedCopies drops it).
  if (!kept_of_copy.empty()) {
    for (int t = 0; t < old; ++t) {
      for (int s = 0; s < 3; ++s) {
        const auto it = kept_of_copy.find(mesh->triangles(s, t));
        if (it != kept_of_copy.end()) mesh->triangles(s, t) = it->second;
      }
    }
  }
  mesh->triangles.conservativeResize(3, old + static_cast<int>(added.size()));
  for (size_t t = 0; t < added.size(); ++t) {
    mesh->triangles.col(old + t) << added[t][0], added[t][1], added[t][2];
  }
  if (!mesh->file_face.empty())
    mesh->file_face.resize(mesh->num_triangles(), -1);
  return patches;
}

std::vector<int> RemoveWeldedCopies(std::vector<HolePatch>* patches,
                                    TriangleMesh* mesh) {
  const int n = mesh->num_vertices();
  std::vector<int> new_index(n, 0);
  for (const HolePatch& patch : *patches) {
    for (const auto& [copy, kept] : patch.welded) new_index[copy] = -1;
  }
  int next = 0;
  for (int v = 0; v < n; ++v) {
    if (new_index[v] == 0) new_index[v] = next++;
  }
  if (next == n) return new_index;
  Eigen::Matrix3Xd positions(3, next);
  for (int v = 0; v < n; ++v) {
    if (new_index[v] >= 0) positions.col(new_index[v]) = mesh->positions.col(v);
  }
  mesh->positions = std::move(positions);
  for (auto& [name, values] : mesh->vertex_properties) {
    Eigen::VectorXd kept(next);
    for (int v = 0; v < n; ++v) {
      if (new_index[v] >= 0) kept[new_index[v]] = values[v];
    }
    values = std::move(kept);
  }
  if (!mesh->file_vertex.empty()) {
    std::vector<int> kept(next);
    for (int v = 0; v < n; ++v) {
      if (new_index[v] >= 0) kept[new_index[v]] = mesh->file_vertex[v];
    }
    mesh->file_vertex = std::move(kept);
  }
  for (int t = 0; t < mesh->num_triangles(); ++t) {
    for (int s = 0; s < 3; ++s)
      mesh->triangles(s, t) = new_index[mesh->triangles(s, t)];
  }
  for (HolePatch& patch : *patches) {
    for (int& v : patch.new_vertices) v = new_index[v];
  }
  for (const HolePatch& patch : *patches) {
    for (const auto& [copy, kept] : patch.welded)
      new_index[copy] = new_index[kept];
  }
  return new_index;
}

namespace {

// One patch's triangles with their halfedges, for splits and swaps.
class PatchTriangulation {
 public:
  PatchTriangulation(std::vector<std::array<int, 3>> triangles)
      : triangles_(std::move(triangles)) {
    for (size_t t = 0; t < triangles_.size(); ++t) Link(static_cast<int>(t));
  }

  const std::vector<std::array<int, 3>>& triangles() const {
    return triangles_;
  }

  // Replaces triangle t = (a, b, c) by (a, b, m), (b, c, m), (c, a, m).
  void Split(int t, int m) {
    const std::array<int, 3> old = triangles_[t];
    Unlink(t);
    triangles_[t] = {old[0], old[1], m};
    Link(t);
    triangles_.push_back({old[1], old[2], m});
    Link(static_cast<int>(triangles_.size()) - 1);
    triangles_.push_back({old[2], old[0], m});
    Link(static_cast<int>(triangles_.size()) - 1);
  }

  // Swaps the edge a -> b of triangle t if both its triangles are in the
  // patch, the swapped edge is new, and the angles opposite (a, b) sum to
  // more than pi (the edge is not locally Delaunay).  Returns whether it
  // swapped, and then the other triangle's index in *other.
  bool RelaxEdge(int t, int corner, const Eigen::Matrix3Xd& x,
                 const std::unordered_set<std::uint64_t>& mesh_edges,
                 int* other) {
    const int a = triangles_[t][corner], b = triangles_[t][(corner + 1) % 3];
    const int c = triangles_[t][(corner + 2) % 3];
    const auto it = halfedge_.find(DirectedKey(b, a));
    if (it == halfedge_.end()) return false;  // a loop edge
    const int u = it->second;
    int d = -1;
    for (int s = 0; s < 3; ++s) {
      if (triangles_[u][s] != a && triangles_[u][s] != b) d = triangles_[u][s];
    }
    if (halfedge_.count(DirectedKey(c, d)) ||
        halfedge_.count(DirectedKey(d, c)) ||
        mesh_edges.count(UndirectedKey(c, d)) || x.col(c) == x.col(d)) {
      return false;
    }
    auto angle = [&](int apex, int p, int q) {
      const Eigen::Vector3d e1 = x.col(p) - x.col(apex);
      const Eigen::Vector3d e2 = x.col(q) - x.col(apex);
      return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    };
    if (angle(c, a, b) + angle(d, a, b) <= kPi + 1e-12) return false;
    Unlink(t);
    Unlink(u);
    // (a, b, c) and (b, a, d) become (a, d, c) and (b, c, d).
    triangles_[t] = {a, d, c};
    triangles_[u] = {b, c, d};
    Link(t);
    Link(u);
    *other = u;
    return true;
  }

 private:
  void Link(int t) {
    for (int s = 0; s < 3; ++s) {
      halfedge_[DirectedKey(triangles_[t][s], triangles_[t][(s + 1) % 3])] = t;
    }
  }
  void Unlink(int t) {
    for (int s = 0; s < 3; ++s) {
      halfedge_.erase(
          DirectedKey(triangles_[t][s], triangles_[t][(s + 1) % 3]));
    }
  }

  std::vector<std::array<int, 3>> triangles_;
  std::unordered_map<std::uint64_t, int> halfedge_;
};

// Swaps edges until every interior patch edge of the triangles `seeds`
// (all if empty), and of every triangle a swap touches, is locally Delaunay
// (or a bounded number of edges has been looked at).  A work list, not
// sweeps: a swap or a split can only break the edges of the triangles it
// made.
void RelaxAll(const Eigen::Matrix3Xd& x,
              const std::unordered_set<std::uint64_t>& mesh_edges,
              PatchTriangulation* patch, std::vector<int> seeds = {}) {
  const int count = static_cast<int>(patch->triangles().size());
  if (seeds.empty()) {
    for (int t = 0; t < count; ++t) seeds.push_back(t);
  }
  std::vector<std::pair<int, int>> pending;  // (triangle, corner)
  for (auto t = seeds.rbegin(); t != seeds.rend(); ++t) {
    for (int corner = 2; corner >= 0; --corner)
      pending.emplace_back(*t, corner);
  }
  // The old bound of 100 sweeps over every edge.
  long budget = 300L * count;
  while (!pending.empty() && budget-- > 0) {
    const auto [t, corner] = pending.back();
    pending.pop_back();
    int u = -1;
    if (!patch->RelaxEdge(t, corner, x, mesh_edges, &u)) continue;
    for (int c = 2; c >= 0; --c) {
      pending.emplace_back(u, c);
      pending.emplace_back(t, c);
    }
  }
}

}  // namespace

void RefineHolePatches(const MeshTopology& topology,
                       const RefinementOptions& options,
                       std::vector<HolePatch>* patches, TriangleMesh* mesh) {
  // sigma_v: the mean length of the mesh edges at each loop vertex; and
  // the mesh edges at the loop vertices, the only ones a swap inside a
  // patch could repeat.  Both over the patches' vertices alone, so that the
  // cost follows the holes.
  std::vector<double> sigma(mesh->num_vertices(), 0.0);
  std::unordered_set<std::uint64_t> mesh_edges;
  std::vector<char> on_loop(topology.num_vertices, 0);
  for (const HolePatch& hole : *patches) {
    for (int t = hole.first_triangle;
         t < hole.first_triangle + hole.num_triangles; ++t) {
      for (int s = 0; s < 3; ++s) {
        const int v = mesh->triangles(s, t);
        if (v < topology.num_vertices) on_loop[v] = 1;
      }
    }
  }
  for (int v = 0; v < topology.num_vertices; ++v) {
    if (!on_loop[v]) continue;
    double sum = 0;
    const int begin = topology.ring_offsets[v],
              end = topology.ring_offsets[v + 1];
    for (int r = begin; r < end; ++r) {
      const int w = topology.ring_neighbors[r];
      sum += (mesh->positions.col(w) - mesh->positions.col(v)).norm();
      mesh_edges.insert(UndirectedKey(v, w));
    }
    if (end > begin) sigma[v] = sum / (end - begin);
  }
  // A welded copy's edges are now the kept vertex's.
  for (const HolePatch& hole : *patches) {
    for (const auto& [copy, kept] : hole.welded) {
      for (int r = topology.ring_offsets[copy];
           r < topology.ring_offsets[copy + 1]; ++r) {
        mesh_edges.insert(UndirectedKey(kept, topology.ring_neighbors[r]));
      }
    }
  }
  std::vector<Eigen::Vector3d> new_points;
  auto position = [&](int v) -> Eigen::Vector3d {
    return v < mesh->num_vertices() ? Eigen::Vector3d(mesh->positions.col(v))
                                    : new_points[v - mesh->num_vertices()];
  };
  // Positions of the mesh and the points added so far, for the relaxation:
  // copied once, then appended to.
  Eigen::Matrix3Xd x = mesh->positions;
  auto sync_positions = [&]() {
    const Eigen::Index known = x.cols();
    x.conservativeResize(
        3, mesh->num_vertices() + static_cast<Eigen::Index>(new_points.size()));
    for (Eigen::Index c = known; c < x.cols(); ++c)
      x.col(c) = new_points[c - mesh->num_vertices()];
  };
  std::vector<std::vector<std::array<int, 3>>> refined(patches->size());
  for (size_t h = 0; h < patches->size(); ++h) {
    HolePatch& hole = (*patches)[h];
    std::vector<std::array<int, 3>> triangles;
    for (int t = hole.first_triangle;
         t < hole.first_triangle + hole.num_triangles; ++t) {
      triangles.push_back({mesh->triangles(0, t), mesh->triangles(1, t),
                           mesh->triangles(2, t)});
    }
    PatchTriangulation patch(std::move(triangles));
    sync_positions();
    RelaxAll(x, mesh_edges, &patch);
    for (int round = 0; round < options.max_rounds; ++round) {
      std::vector<int> touched;  // the split triangles and their new ones
      const int count = static_cast<int>(patch.triangles().size());
      for (int t = 0; t < count; ++t) {
        const std::array<int, 3> tri = patch.triangles()[t];
        const Eigen::Vector3d c =
            (position(tri[0]) + position(tri[1]) + position(tri[2])) / 3;
        const double sigma_c =
            (sigma[tri[0]] + sigma[tri[1]] + sigma[tri[2]]) / 3;
        bool dense_enough = false;
        for (int s = 0; s < 3; ++s) {
          const double d = options.density * (c - position(tri[s])).norm();
          if (d <= sigma_c || d <= sigma[tri[s]]) dense_enough = true;
        }
        if (dense_enough) continue;
        const int m =
            mesh->num_vertices() + static_cast<int>(new_points.size());
        new_points.push_back(c);
        sigma.push_back(sigma_c);
        hole.new_vertices.push_back(m);
        patch.Split(t, m);
        touched.push_back(t);
      }
      if (touched.empty()) break;
      for (int t = count; t < static_cast<int>(patch.triangles().size()); ++t)
        touched.push_back(t);
      sync_positions();
      RelaxAll(x, mesh_edges, &patch, std::move(touched));
    }
    refined[h] = patch.triangles();
  }
  // Rewrite: the mesh's own triangles, then each patch's.
  const int kept =
      patches->empty() ? mesh->num_triangles() : (*patches)[0].first_triangle;
  int total = kept;
  for (const auto& triangles : refined)
    total += static_cast<int>(triangles.size());
  mesh->triangles.conservativeResize(3, total);
  int next = kept;
  for (size_t h = 0; h < patches->size(); ++h) {
    (*patches)[h].first_triangle = next;
    (*patches)[h].num_triangles = static_cast<int>(refined[h].size());
    for (const auto& t : refined[h]) {
      mesh->triangles.col(next++) << t[0], t[1], t[2];
    }
  }
  const int old_vertices = mesh->num_vertices();
  mesh->positions.conservativeResize(
      3, old_vertices + static_cast<int>(new_points.size()));
  for (size_t s = 0; s < new_points.size(); ++s)
    mesh->positions.col(old_vertices + s) = new_points[s];
  for (auto& [name, values] : mesh->vertex_properties) {
    values.conservativeResize(mesh->num_vertices());
    values.tail(new_points.size()).setZero();
  }
  if (!mesh->file_vertex.empty())
    mesh->file_vertex.resize(mesh->num_vertices(), -1);
  if (!mesh->file_face.empty())
    mesh->file_face.resize(mesh->num_triangles(), -1);
}

void InitialFairing(const MeshTopology& topology, const std::vector<char>& free,
                    TriangleMesh* mesh) {
  const int n = topology.num_vertices;
  std::vector<int> free_index(n, -1);
  int num_free = 0;
  for (int v = 0; v < n; ++v) {
    if (free[v]) free_index[v] = num_free++;
  }
  if (num_free == 0) return;
  // Rows of the umbrella operator that touch a free vertex: L_f y + r = 0 in
  // the least-squares sense, y the free positions, r the fixed part.
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<Eigen::Vector3d> fixed_part;
  int row = 0;
  for (int v = 0; v < n; ++v) {
    const int begin = topology.ring_offsets[v],
              end = topology.ring_offsets[v + 1];
    bool touches = free[v] != 0;
    for (int r = begin; r < end && !touches; ++r)
      touches = free[topology.ring_neighbors[r]] != 0;
    if (!touches || end == begin) continue;
    const double w = 1.0 / (end - begin);
    Eigen::Vector3d fixed_sum = Eigen::Vector3d::Zero();
    auto add = [&](int vertex, double coefficient) {
      if (free_index[vertex] >= 0) {
        entries.emplace_back(row, free_index[vertex], coefficient);
      } else {
        fixed_sum += coefficient * mesh->positions.col(vertex);
      }
    };
    add(v, 1.0);
    for (int r = begin; r < end; ++r) add(topology.ring_neighbors[r], -w);
    fixed_part.push_back(fixed_sum);
    ++row;
  }
  Eigen::SparseMatrix<double> L(row, num_free);
  L.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixXd r(row, 3);
  for (int s = 0; s < row; ++s) r.row(s) = fixed_part[s].transpose();
  const Eigen::SparseMatrix<double> normal = L.transpose() * L;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return;  // keep the start
  const Eigen::MatrixXd rhs = -(L.transpose() * r);
  const Eigen::MatrixXd y = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !y.allFinite()) return;
  for (int v = 0; v < n; ++v) {
    if (free_index[v] >= 0)
      mesh->positions.col(v) = y.row(free_index[v]).transpose();
  }
}

}  // namespace willmore
