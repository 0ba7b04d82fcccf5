#include "willmore/edge_flips.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "willmore/mesh_measures.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {
namespace {

// A jittered n x n grid in the plane z = 0, each cell split by a diagonal
// chosen at random: far from Delaunay.
TriangleMesh JitteredPlanarGrid(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::bernoulli_distribution coin(0.5);
  TriangleMesh mesh;
  mesh.positions.resize(3, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool rim = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      mesh.positions.col(i * n + j) << i + (rim ? 0 : jitter(random)),
          j + (rim ? 0 : jitter(random)), 0;
    }
  }
  mesh.triangles.resize(3, 2 * (n - 1) * (n - 1));
  int t = 0;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + n, c = b + 1, d = a + 1;
      if (coin(random)) {
        mesh.triangles.col(t++) << a, b, c;
        mesh.triangles.col(t++) << a, c, d;
      } else {
        mesh.triangles.col(t++) << a, b, d;
        mesh.triangles.col(t++) << b, c, d;
      }
    }
  }
  return mesh;
}

double CornerAngleAt(const Eigen::Vector3d& o, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - o, w = b - o;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

// The largest alpha + alpha' - pi over the interior edges.
double LargestDelaunayExcess(const TriangleMesh& mesh) {
  const MeshTopology topology = BuildTopology(mesh);
  double largest = -M_PI;
  for (const Diamond& d : topology.diamonds) {
    const Eigen::Vector3d pk = mesh.positions.col(d.k()),
                          pj = mesh.positions.col(d.j()),
                          pl = mesh.positions.col(d.l()),
                          pi = mesh.positions.col(d.i());
    largest = std::max(
        largest, CornerAngleAt(pk, pi, pj) + CornerAngleAt(pl, pi, pj) - M_PI);
  }
  return largest;
}

std::set<std::pair<int, int>> EdgeSet(const Eigen::Matrix3Xi& triangles) {
  std::set<std::pair<int, int>> edges;
  for (int t = 0; t < triangles.cols(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int a = triangles(c, t), b = triangles((c + 1) % 3, t);
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return edges;
}

// In the plane W_v vanishes exactly where every edge at v is Delaunay (the
// sum of pi - alpha - alpha' over v's edges telescopes to 2 pi), so the
// flipped grid's interior vertices must have W_v = 0 to roundoff, where
// the input's do not.
TEST(EdgeFlipsTest, APlanarGridBecomesDelaunayWithZeroEnergy) {
  TriangleMesh mesh = JitteredPlanarGrid(12, 5);
  EdgeFlipOptions options;
  options.tolerance = 0;
  options.max_flips_per_edge = 100;
  EnergyOptions energy_options;
  energy_options.boundary = BoundaryMode::kFixed;
  const double before = WillmoreEnergy(BuildTopology(mesh), energy_options)
                            .VertexEnergies(mesh.positions)
                            .maxCoeff();
  ASSERT_GT(LargestDelaunayExcess(mesh), 0.3);
  ASSERT_GT(before, 0.3);
  const EdgeFlipResult result =
      FlipTowardDelaunay(mesh.positions, mesh.triangles, {}, options);
  EXPECT_GT(result.flips, 10);
  mesh.triangles = result.triangles;
  EXPECT_LE(LargestDelaunayExcess(mesh), 1e-12);
  const MeshTopology topology = BuildTopology(mesh);
  EXPECT_TRUE(topology.consistently_oriented);
  const Eigen::VectorXd after =
      WillmoreEnergy(topology, energy_options).VertexEnergies(mesh.positions);
  EXPECT_LE(after.cwiseAbs().maxCoeff(), 1e-12);
  // Every triangle still faces up.
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3d a = mesh.positions.col(mesh.triangles(0, t)),
                          b = mesh.positions.col(mesh.triangles(1, t)),
                          c = mesh.positions.col(mesh.triangles(2, t));
    EXPECT_GT((b - a).cross(c - a).z(), 0) << "triangle " << t;
  }
}

// The edges of a torus grid's quadrilaterals are cocircular (isosceles
// trapezoids): both diagonals are Delaunay, and the margin keeps them.
TEST(EdgeFlipsTest, CocircularQuadrilateralsKeepTheirDiagonals) {
  const TriangleMesh torus = TorusOfRevolution(3, 1, 12, 30);
  const EdgeFlipResult result =
      FlipTowardDelaunay(torus.positions, torus.triangles);
  EXPECT_EQ(result.flips, 0);
  EXPECT_EQ(result.triangles, torus.triangles);
}

// Only edges whose four diamond vertices may move are flipped, and the
// result is a closed, oriented manifold of the same genus whose vertices
// keep three edges or more.
TEST(EdgeFlipsTest, HeldVerticesKeepTheirEdgesAndTheSurfaceStaysClosed) {
  TriangleMesh mesh = SubdivideMidpoint(Icosphere(2));
  // Stretch it into a spheroid and move every vertex a little, so that
  // many edges are far from Delaunay.
  for (int v = 0; v < mesh.num_vertices(); ++v) mesh.positions(2, v) *= 3;
  PerturbVertices(0.02, 7, &mesh);
  std::vector<char> movable(mesh.num_vertices(), 1);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (mesh.positions(0, v) < 0) movable[v] = 0;
  EdgeFlipOptions options;
  options.tolerance = 0.05;
  const EdgeFlipResult result =
      FlipTowardDelaunay(mesh.positions, mesh.triangles, movable, options);
  ASSERT_GT(result.flips, 20);
  const std::set<std::pair<int, int>> before = EdgeSet(mesh.triangles),
                                      after = EdgeSet(result.triangles);
  EXPECT_EQ(before.size(), after.size());
  for (const auto& [a, b] : before) {
    if (!movable[a] || !movable[b]) {
      EXPECT_TRUE(after.count({a, b})) << a << "-" << b;
    }
  }
  TriangleMesh flipped = mesh;
  flipped.triangles = result.triangles;
  const MeshTopology topology = BuildTopology(flipped);
  EXPECT_TRUE(topology.is_closed());
  EXPECT_TRUE(topology.consistently_oriented);
  EXPECT_EQ(
      flipped.num_vertices() - topology.num_edges() + flipped.num_triangles(),
      2);
  for (int v = 0; v < flipped.num_vertices(); ++v)
    EXPECT_GE(topology.ring_offsets[v + 1] - topology.ring_offsets[v], 3);
  // The same surface, to the order of the flipped quadrilaterals' bend.
  EXPECT_NEAR(EnclosedVolume(flipped.positions, flipped.triangles),
              EnclosedVolume(mesh.positions, mesh.triangles),
              1e-2 * EnclosedVolume(mesh.positions, mesh.triangles));
}

// No flip across a crease: on the grid wrapped around a cylinder, a fold
// limit below the smallest dihedral angle between neighbouring triangles
// keeps every edge, where a larger limit flips many.  (The grid's rim
// columns run along the axis, so the triangles at them are coplanar: they
// are held.)
TEST(EdgeFlipsTest, CreasesAreNotFlipped) {
  const int n = 12;
  TriangleMesh mesh = JitteredPlanarGrid(n, 9);
  std::vector<char> movable(mesh.num_vertices(), 1);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (v < n || v >= n * (n - 1)) movable[v] = 0;
    const double angle = mesh.positions(0, v) / 2;
    mesh.positions(0, v) = 2 * std::sin(angle);
    mesh.positions(2, v) = 2 * std::cos(angle);
  }
  double smallest = M_PI;
  for (const Diamond& d : BuildTopology(mesh).diamonds) {
    if (!movable[d.i()] || !movable[d.j()] || !movable[d.k()] ||
        !movable[d.l()]) {
      continue;
    }
    smallest = std::min(
        smallest,
        DihedralAngle(mesh.positions.col(d.i()), mesh.positions.col(d.j()),
                      mesh.positions.col(d.l()), mesh.positions.col(d.k())));
  }
  ASSERT_GT(smallest, 1e-4);
  EdgeFlipOptions options;
  options.tolerance = 0;
  options.max_fold = 1;
  EXPECT_GT(FlipTowardDelaunay(mesh.positions, mesh.triangles, movable, options)
                .flips,
            10);
  options.max_fold = 0.9 * smallest;
  const EdgeFlipResult result =
      FlipTowardDelaunay(mesh.positions, mesh.triangles, movable, options);
  EXPECT_EQ(result.flips, 0);
  EXPECT_EQ(result.triangles, mesh.triangles);
}

}  // namespace
}  // namespace willmore
