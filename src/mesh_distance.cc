#include "willmore/mesh_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "willmore/mesh_measures.h"

namespace willmore {

double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  // The closest point by Voronoi regions of the vertices, edges and face.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    return (p - (a + d1 / (d1 - d3) * ab)).norm();
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    return (p - (a + d2 / (d2 - d6) * ac)).norm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denominator = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

SurfaceDistance::SurfaceDistance(const TriangleMesh& reference)
    : reference_(reference) {
  const Eigen::Vector3d lo = reference.positions.rowwise().minCoeff();
  const Eigen::Vector3d hi = reference.positions.rowwise().maxCoeff();
  // Cells about an edge long, so that a point near the surface finds its
  // nearest triangle among a few in its own cell (a region cut from a
  // mesh, a disk of a few hundred triangles, held ten or more a cell in
  // cells of diagonal / cbrt(T), and the known-hole tests spent most of
  // their time here); but at most about 2 T cells, which bounds the
  // memory of a compact surface's grid.
  const double diagonal = (hi - lo).norm();
  const int num_triangles = std::max(1, reference.num_triangles());
  const double area = SurfaceArea(reference.positions, reference.triangles);
  const Eigen::Vector3d extent = hi - lo;
  cell_ = std::max({std::sqrt(area / num_triangles),
                    std::cbrt(extent.prod() / (2.0 * num_triangles)),
                    diagonal / 1000, 1e-300});
  origin_ = lo;
  for (int c = 0; c < 3; ++c) {
    size_[c] =
        std::max(1, static_cast<int>(std::ceil((hi[c] - lo[c]) / cell_)));
  }
  cells_.resize(static_cast<size_t>(size_[0]) * size_[1] * size_[2]);
  for (int t = 0; t < reference.num_triangles(); ++t) {
    Eigen::Vector3d tlo = reference.positions.col(reference.triangles(0, t));
    Eigen::Vector3d thi = tlo;
    for (int s = 1; s < 3; ++s) {
      tlo = tlo.cwiseMin(reference.positions.col(reference.triangles(s, t)));
      thi = thi.cwiseMax(reference.positions.col(reference.triangles(s, t)));
    }
    Eigen::Vector3i a, b;
    for (int c = 0; c < 3; ++c) {
      a[c] = std::clamp(static_cast<int>((tlo[c] - origin_[c]) / cell_), 0,
                        size_[c] - 1);
      b[c] = std::clamp(static_cast<int>((thi[c] - origin_[c]) / cell_), 0,
                        size_[c] - 1);
    }
    for (int x = a[0]; x <= b[0]; ++x)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int z = a[2]; z <= b[2]; ++z)
          cells_[(static_cast<size_t>(x) * size_[1] + y) * size_[2] + z]
              .push_back(t);
  }
}

double SurfaceDistance::operator()(const Eigen::Vector3d& p) const {
  // Search shells of cells around p until the nearest triangle found is
  // closer than anything an unsearched shell could hold.
  Eigen::Vector3i centre;
  for (int c = 0; c < 3; ++c) {
    centre[c] =
        std::clamp(static_cast<int>(std::floor((p[c] - origin_[c]) / cell_)), 0,
                   size_[c] - 1);
  }
  // q, the nearest point of the grid's box to p, lies in the centre cell,
  // and for every point y of the box |p - y|^2 >= |p - q|^2 + |q - y|^2
  // (q is p's projection onto a convex set).  Shells 0 .. s - 1 cover the
  // box of cells centre +- (s - 1), and a point beyond it is farther from q
  // than that box's nearest face, (s - 1) cells beyond the centre cell's:
  // once best is within the bound, the nearest triangle's nearest point
  // lies in a searched cell (a triangle is in every cell its bounding box
  // meets).  Most points lie near the surface, so one cell usually settles
  // them instead of the 27 about it.
  Eigen::Vector3d q;
  for (int c = 0; c < 3; ++c) {
    q[c] = std::clamp(p[c], origin_[c], origin_[c] + size_[c] * cell_);
  }
  const double offset2 = (p - q).squaredNorm();
  double to_faces = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c) {
    const double below = q[c] - (origin_[c] + centre[c] * cell_);
    const double above = origin_[c] + (centre[c] + 1) * cell_ - q[c];
    to_faces = std::min({to_faces, std::max(below, 0.0), std::max(above, 0.0)});
  }
  double best = std::numeric_limits<double>::infinity();
  const int max_shell = size_.maxCoeff();
  for (int shell = 0; shell <= max_shell; ++shell) {
    const double beyond = to_faces + (shell - 1) * cell_;
    const double unsearched = std::sqrt(offset2 + beyond * beyond);
    if (shell > 0 && best <= unsearched) break;
    for (int x = centre[0] - shell; x <= centre[0] + shell; ++x) {
      if (x < 0 || x >= size_[0]) continue;
      for (int y = centre[1] - shell; y <= centre[1] + shell; ++y) {
        if (y < 0 || y >= size_[1]) continue;
        for (int z = centre[2] - shell; z <= centre[2] + shell; ++z) {
          if (z < 0 || z >= size_[2]) continue;
          if (std::max({std::abs(x - centre[0]), std::abs(y - centre[1]),
                        std::abs(z - centre[2])}) != shell) {
            continue;
          }
          // A cell no nearer than the nearest triangle found holds
          // nothing nearer.
          const Eigen::Vector3i cell(x, y, z);
          double gap2 = 0;
          for (int c = 0; c < 3; ++c) {
            const double lo = origin_[c] + cell[c] * cell_;
            const double gap = std::max({lo - p[c], p[c] - (lo + cell_), 0.0});
            gap2 += gap * gap;
          }
          if (gap2 >= best * best) continue;
          for (int t :
               cells_[(static_cast<size_t>(x) * size_[1] + y) * size_[2] + z]) {
            const Eigen::Matrix3Xi& f = reference_.triangles;
            best = std::min(best, PointTriangleDistance(
                                      p, reference_.positions.col(f(0, t)),
                                      reference_.positions.col(f(1, t)),
                                      reference_.positions.col(f(2, t))));
          }
        }
      }
    }
  }
  return best;
}

namespace {

using Corner = std::array<double, 3>;
using CornerTriple = std::array<Corner, 3>;

CornerTriple SortedCorners(const TriangleMesh& mesh, int t) {
  CornerTriple corners;
  for (int s = 0; s < 3; ++s) {
    const Eigen::Vector3d p = mesh.positions.col(mesh.triangles(s, t));
    corners[s] = {p[0], p[1], p[2]};
  }
  std::sort(corners.begin(), corners.end());
  return corners;
}

// A hash of the corners' bit patterns (-0 taken as +0, which compares
// equal to it).
uint64_t HashCorners(const CornerTriple& corners) {
  uint64_t hash = 1469598103934665603ull;
  for (const Corner& corner : corners) {
    for (double x : corner) {
      const double positive_zero = x + 0.0;
      uint64_t bits;
      std::memcpy(&bits, &positive_zero, sizeof(bits));
      hash = (hash ^ bits) * 1099511628211ull;
      hash ^= hash >> 29;
    }
  }
  return hash;
}

}  // namespace

std::vector<int> AddedTriangles(const TriangleMesh& filled,
                                const TriangleMesh& original) {
  // The original's triangles sorted by the hash of their corners: a set of
  // 2M corner triples cost seconds in comparisons and allocations.
  std::vector<std::pair<uint64_t, int>> known(original.num_triangles());
  for (int t = 0; t < original.num_triangles(); ++t)
    known[t] = {HashCorners(SortedCorners(original, t)), t};
  std::sort(known.begin(), known.end());
  std::vector<int> added;
  for (int t = 0; t < filled.num_triangles(); ++t) {
    const CornerTriple corners = SortedCorners(filled, t);
    const uint64_t hash = HashCorners(corners);
    bool found = false;
    for (auto it = std::lower_bound(known.begin(), known.end(),
                                    std::make_pair(hash, -1));
         it != known.end() && it->first == hash && !found; ++it) {
      found = SortedCorners(original, it->second) == corners;
    }
    if (!found) added.push_back(t);
  }
  return added;
}

DistanceStatistics TriangleDistances(
    const TriangleMesh& mesh, const std::vector<int>& triangles,
    const std::function<double(const Eigen::Vector3d&)>& reference) {
  DistanceStatistics statistics;
  double sum = 0;
  auto sample = [&](const Eigen::Vector3d& p) {
    const double d = reference(p);
    sum += d;
    if (d > statistics.max) {
      statistics.max = d;
      statistics.farthest = p;
    }
    ++statistics.samples;
  };
  for (int t : triangles) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int s = 0; s < 3; ++s) {
      const Eigen::Vector3d p = mesh.positions.col(mesh.triangles(s, t));
      sample(p);
      centroid += p / 3;
    }
    sample(centroid);
  }
  if (statistics.samples > 0) statistics.mean = sum / statistics.samples;
  return statistics;
}

}  // namespace willmore
