#include "willmore/edge_flips.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace willmore {
namespace {

// The angle at o between the arms to a and b, in [0, pi].
double Angle(const Eigen::Vector3d& o, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - o, w = b - o;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

// The unnormalised normal of the triangle (a, b, c).
Eigen::Vector3d AreaVector(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  return (b - a).cross(c - a);
}

// True when the directions of u and w lie within the angle whose cosine is
// cos_angle of each other.
bool Within(const Eigen::Vector3d& u, const Eigen::Vector3d& w,
            double cos_angle) {
  const double norms = u.norm() * w.norm();
  return norms > 0 && u.dot(w) >= cos_angle * norms;
}

// Triangles with halfedge h = 3 t + c running from corner c to corner c + 1
// (mod 3), its twin, and each vertex's neighbours, kept up to date by Flip.
class FlipMesh {
 public:
  FlipMesh(const Eigen::Matrix3Xi& triangles, int num_vertices)
      : triangles_(triangles),
        twin_(3 * triangles.cols(), -1),
        neighbours_(num_vertices),
        on_boundary_(num_vertices, 0) {
    std::vector<std::pair<uint64_t, int>> keys;
    keys.reserve(3 * triangles.cols());
    for (int h = 0; h < 3 * triangles.cols(); ++h) {
      const int a = From(h), b = To(h);
      keys.emplace_back(
          (uint64_t(std::min(a, b)) << 32) | uint64_t(std::max(a, b)), h);
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 0; i < keys.size(); ++i) {
      const bool first = i == 0 || keys[i - 1].first != keys[i].first;
      if (first) {
        const int a = static_cast<int>(keys[i].first >> 32);
        const int b = static_cast<int>(keys[i].first & 0xffffffffu);
        neighbours_[a].push_back(b);
        neighbours_[b].push_back(a);
      }
      // Exactly two halfedges in opposite directions make an interior edge.
      const bool pair =
          i + 1 < keys.size() && keys[i + 1].first == keys[i].first &&
          (i + 2 == keys.size() || keys[i + 2].first != keys[i].first) && first;
      if (!pair) continue;
      const int h = keys[i].second, g = keys[i + 1].second;
      if (From(h) != To(g) || To(h) != From(g)) continue;
      twin_[h] = g;
      twin_[g] = h;
    }
    for (int h = 0; h < 3 * triangles.cols(); ++h) {
      if (twin_[h] >= 0) continue;
      on_boundary_[From(h)] = 1;
      on_boundary_[To(h)] = 1;
    }
  }

  int From(int h) const { return triangles_(h % 3, h / 3); }
  int To(int h) const { return triangles_((h % 3 + 1) % 3, h / 3); }
  // The corner of h's triangle opposite h.
  int Opposite(int h) const { return triangles_((h % 3 + 2) % 3, h / 3); }
  int Twin(int h) const { return twin_[h]; }
  int Degree(int v) const { return static_cast<int>(neighbours_[v].size()); }
  // The fewest edges v may keep: 3 inside the surface, 2 on its boundary
  // (one triangle).
  int MinDegree(int v) const { return on_boundary_[v] ? 2 : 3; }
  bool Adjacent(int v, int w) const {
    return std::find(neighbours_[v].begin(), neighbours_[v].end(), w) !=
           neighbours_[v].end();
  }
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }

  // Flips the interior edge of h: (a, b, k) and (b, a, l) become (k, a, l)
  // and (l, b, k), in h's and its twin's triangles.  Returns the four
  // halfedges of the quadrilateral's sides.
  std::array<int, 4> Flip(int h) {
    const int g = twin_[h];
    const int t = h / 3, u = g / 3;
    const int a = From(h), b = To(h), k = Opposite(h), l = Opposite(g);
    // The sides' twins, before the triangles are rewritten: k->a and b->k
    // of t, a->l and l->b of u.
    const int ka = twin_[3 * t + (h % 3 + 2) % 3];
    const int bk = twin_[3 * t + (h % 3 + 1) % 3];
    const int al = twin_[3 * u + (g % 3 + 1) % 3];
    const int lb = twin_[3 * u + (g % 3 + 2) % 3];
    triangles_.col(t) << k, a, l;  // halfedges k->a, a->l, l->k
    triangles_.col(u) << l, b, k;  // halfedges l->b, b->k, k->l
    auto link = [this](int x, int y) {
      twin_[x] = y;
      if (y >= 0) twin_[y] = x;
    };
    link(3 * t + 0, ka);
    link(3 * t + 1, al);
    link(3 * u + 0, lb);
    link(3 * u + 1, bk);
    link(3 * t + 2, 3 * u + 2);
    auto erase = [this](int v, int w) {
      auto& list = neighbours_[v];
      list.erase(std::find(list.begin(), list.end(), w));
    };
    erase(a, b);
    erase(b, a);
    neighbours_[k].push_back(l);
    neighbours_[l].push_back(k);
    return {3 * t + 0, 3 * t + 1, 3 * u + 0, 3 * u + 1};
  }

 private:
  Eigen::Matrix3Xi triangles_;
  std::vector<int> twin_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<char> on_boundary_;
};

}  // namespace

EdgeFlipResult FlipTowardDelaunay(const Eigen::Matrix3Xd& positions,
                                  const Eigen::Matrix3Xi& triangles,
                                  const std::vector<char>& movable,
                                  const EdgeFlipOptions& options) {
  const int n = static_cast<int>(positions.cols());
  FlipMesh mesh(triangles, n);
  const double cos_fold = std::cos(options.max_fold);
  auto may_move = [&](int v) { return movable.empty() || movable[v] != 0; };
  // Whether the edge of h should be flipped now.
  auto should_flip = [&](int h) {
    const int g = mesh.Twin(h);
    if (g < 0) return false;
    const int a = mesh.From(h), b = mesh.To(h);
    const int k = mesh.Opposite(h), l = mesh.Opposite(g);
    if (k == l || !may_move(a) || !may_move(b) || !may_move(k) ||
        !may_move(l) || mesh.Degree(a) <= mesh.MinDegree(a) ||
        mesh.Degree(b) <= mesh.MinDegree(b) || mesh.Adjacent(k, l)) {
      return false;
    }
    const Eigen::Vector3d pa = positions.col(a), pb = positions.col(b),
                          pk = positions.col(k), pl = positions.col(l);
    if (!(Angle(pk, pa, pb) + Angle(pl, pb, pa) > M_PI + options.tolerance))
      return false;
    // No flip across a crease, and none that folds the new pair.
    const Eigen::Vector3d old_t = AreaVector(pa, pb, pk),
                          old_u = AreaVector(pb, pa, pl);
    const Eigen::Vector3d new_t = AreaVector(pk, pa, pl),
                          new_u = AreaVector(pl, pb, pk);
    return Within(old_t, old_u, cos_fold) && Within(new_t, new_u, cos_fold) &&
           Within(new_t, old_t + old_u, cos_fold) &&
           Within(new_u, old_t + old_u, cos_fold);
  };
  // A stack of halfedges to look at, each edge once at first; a flip puts
  // the quadrilateral's four sides back on it.
  std::vector<int> stack;
  for (int h = 3 * static_cast<int>(triangles.cols()) - 1; h >= 0; --h)
    if (mesh.Twin(h) > h) stack.push_back(h);
  const int64_t max_flips =
      int64_t(options.max_flips_per_edge) * std::max<size_t>(1, stack.size());
  EdgeFlipResult result;
  while (!stack.empty() && result.flips < max_flips) {
    const int h = stack.back();
    stack.pop_back();
    if (!should_flip(h)) continue;
    for (int side : mesh.Flip(h)) stack.push_back(side);
    ++result.flips;
  }
  result.triangles = mesh.triangles();
  return result;
}

}  // namespace willmore
