// The hole's triangulation (Liepa 2003: the minimum-weight programme and
// the refinement to the density around the hole) and the point-to-triangle
// distance the fill's accuracy is measured with: plain Eigen, in the
// willmore::energy layer.  The fairing is tested in fill_holes_test.cc.
#include "willmore/hole_filling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_util.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_measures.h"
#include "willmore/mesh_validation.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

constexpr double kSphereRadius = 1.2;

using testing::LoopWithEdges;

// Throws unless the mesh passes the same validation as every input.
void Validate(const TriangleMesh& mesh) { CheckTriangleMesh(mesh, "filled"); }

TEST(TriangulateHoleTest, FlatHexagonalHoleGetsNMinus2FlatTriangles) {
  // A (numerically) flat annulus with a six-sided hole of 18 edges.
  const TriangleMesh mesh = SphericalHexagon(6, 3, 1e6);
  const MeshTopology topology = BuildTopology(mesh);
  const int hole = LoopWithEdges(topology, 18);
  ASSERT_GE(hole, 0);
  double largest_dihedral = -1;
  const auto triangles =
      TriangulateHole(mesh, topology, hole, &largest_dihedral);
  EXPECT_EQ(triangles.size(), 16u);
  EXPECT_LT(largest_dihedral, 1e-5);
  TriangleMesh filled = mesh;
  TriangulateHoles(topology, {hole}, &filled);
  EXPECT_NO_THROW(Validate(filled));
  const MeshTopology after = BuildTopology(filled);
  EXPECT_EQ(after.num_boundary_loops(), 1);
  // The patch covers the hole: the total area is that of the whole hexagon.
  const double whole = SurfaceArea(SphericalHexagon(6, 0, 1e6).positions,
                                   SphericalHexagon(6, 0, 1e6).triangles);
  EXPECT_NEAR(SurfaceArea(filled.positions, filled.triangles), whole,
              1e-9 * whole);
}

// A bowtie hole of two single triangles of an icosphere, touching at p: the
// loop of six edges passes through both copies of p.  Welded, it splits into
// two triangles, which are the two that were cut, and the copy goes.
TEST(TriangulateHolesTest, PinchedLoopIsWeldedIntoTheTwoTrianglesThatWereCut) {
  const TriangleMesh sphere = Icosphere(2);
  int kept = -1, copy = -1;
  // A lobe radius below a third of an edge takes one triangle a side.
  const TriangleMesh cut = testing::SphereWithBowtieHole(2, 0.05, &kept, &copy);
  ASSERT_EQ(cut.num_triangles(), sphere.num_triangles() - 2);
  ASSERT_EQ(cut.num_vertices(), sphere.num_vertices() + 1);
  ASSERT_GE(copy, 0);
  const MeshTopology topology = BuildTopology(cut);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  ASSERT_EQ(topology.boundary_loops[0].size(), 6u);

  TriangleMesh welded = cut;
  std::vector<HolePatch> patches = TriangulateHoles(topology, {0}, &welded);
  ASSERT_EQ(patches.size(), 1u);
  EXPECT_EQ(patches[0].num_triangles, 2);
  ASSERT_EQ(patches[0].welded.size(), 1u);
  EXPECT_EQ(patches[0].welded[0][0], std::max(kept, copy));
  EXPECT_EQ(patches[0].welded[0][1], std::min(kept, copy));
  const std::vector<int> output_index = RemoveWeldedCopies(&patches, &welded);
  EXPECT_EQ(output_index[copy], output_index[kept]);
  ASSERT_EQ(welded.num_vertices(), sphere.num_vertices());
  EXPECT_NO_THROW(Validate(welded));
  const MeshTopology closed = BuildTopology(welded);
  EXPECT_EQ(closed.num_boundary_loops(), 0);
  EXPECT_EQ(closed.num_vertices - static_cast<int>(closed.diamonds.size()) +
                welded.num_triangles(),
            2);  // the sphere's Euler characteristic
  // The surface is the sphere again: the same area.
  EXPECT_NEAR(SurfaceArea(welded.positions, welded.triangles),
              SurfaceArea(sphere.positions, sphere.triangles), 1e-12);

  // Unwelded, the six-gon is bridged with four triangles and no chord
  // between the copies; the copy stays.
  TriangleMesh bridged = cut;
  std::vector<HolePatch> unwelded =
      TriangulateHoles(topology, {0}, &bridged, /*weld_pinches=*/false);
  EXPECT_EQ(unwelded[0].num_triangles, 4);
  EXPECT_TRUE(unwelded[0].welded.empty());
  EXPECT_EQ(bridged.num_vertices(), cut.num_vertices());
  for (int t = 0; t < bridged.num_triangles(); ++t) {
    int copies = 0;
    for (int s = 0; s < 3; ++s) {
      const int v = bridged.triangles(s, t);
      copies += v == kept || v == copy;
    }
    EXPECT_LE(copies, 1);
  }
}

TEST(RefineHolePatchesTest, PatchGetsTheEdgeDensityAroundTheHole) {
  const TriangleMesh mesh = SphericalHexagon(12, 5, kSphereRadius);
  const MeshTopology topology = BuildTopology(mesh);
  const int hole = LoopWithEdges(topology, 30);
  ASSERT_GE(hole, 0);
  TriangleMesh filled = mesh;
  std::vector<HolePatch> patches = TriangulateHoles(topology, {hole}, &filled);
  RefineHolePatches(topology, {}, &patches, &filled);
  EXPECT_NO_THROW(Validate(filled));
  // The lattice lost 61 vertices (hexagonal distance below 5); the patch
  // should have about as many, with edges about as long as the lattice's.
  EXPECT_GT(patches[0].new_vertices.size(), 30u);
  EXPECT_LT(patches[0].new_vertices.size(), 150u);
  double sum = 0;
  int count = 0;
  for (int t = patches[0].first_triangle;
       t < patches[0].first_triangle + patches[0].num_triangles; ++t) {
    for (int s = 0; s < 3; ++s) {
      sum += (filled.positions.col(filled.triangles(s, t)) -
              filled.positions.col(filled.triangles((s + 1) % 3, t)))
                 .norm();
      ++count;
    }
  }
  const double lattice_spacing = 1.0 / 12;
  EXPECT_GT(sum / count, 0.7 * lattice_spacing);
  EXPECT_LT(sum / count, 1.5 * lattice_spacing);
}

// A 1000-edge hole is split by chords into parts of at most 60 edges before
// Liepa's programme runs (O(n^3) took 39 s for 1285 edges): the patch has
// the n - 2 triangles of any triangulation of an n-gon, lies in the hole's
// plane, and closes the mesh into a valid one.
TEST(TriangulateHoleTest, ThousandEdgeHoleIsSplitAndTriangulated) {
  const TriangleMesh cylinder = OpenCylinder(1000, 3);
  const MeshTopology topology = BuildTopology(cylinder);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  ASSERT_EQ(topology.boundary_loops[0].size(), 1000u);
  double largest_dihedral = -1;
  const auto triangles =
      TriangulateHole(cylinder, topology, 0, &largest_dihedral);
  EXPECT_EQ(triangles.size(), 998u);
  // Every patch triangle is flat in z = 0.02: its angle to the surface
  // across a hole edge (the vertical wall) is pi / 2, and no larger.
  EXPECT_NEAR(largest_dihedral, M_PI / 2, 1e-6);
  TriangleMesh filled = cylinder;
  TriangulateHoles(topology, {0}, &filled);
  EXPECT_NO_THROW(CheckTriangleMesh(filled, "filled cylinder"));
  EXPECT_TRUE(BuildTopology(filled).is_closed());
  // Oriented like the mesh: outward, so the top's normals point up.
  for (int f = cylinder.num_triangles(); f < filled.num_triangles(); ++f) {
    const Eigen::Vector3d a = filled.positions.col(filled.triangles(0, f));
    const Eigen::Vector3d n =
        (filled.positions.col(filled.triangles(1, f)) - a)
            .cross(filled.positions.col(filled.triangles(2, f)) - a);
    EXPECT_GT(n.z(), 0) << f;
  }
}

TEST(MeshDistanceTest, PointTriangleDistanceMatchesClosedForms) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_DOUBLE_EQ(PointTriangleDistance({0.2, 0.2, 3}, a, b, c), 3);
  EXPECT_DOUBLE_EQ(PointTriangleDistance({-3, -4, 0}, a, b, c), 5);
  EXPECT_DOUBLE_EQ(PointTriangleDistance({0.5, -2, 0}, a, b, c), 2);
  EXPECT_NEAR(PointTriangleDistance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);
  // The grid search agrees with brute force on a sphere: at a few points
  // inside and outside the grid, at points scattered about the surface,
  // where the search stops at the first cells, and at points anywhere in a
  // box twice the grid's, many beyond it.
  const TriangleMesh sphere = Icosphere(3);
  const SurfaceDistance distance(sphere);
  std::vector<Eigen::Vector3d> points = {
      Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(2, 1, -1),
      Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-0.5, 0.5, 0.1)};
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian(0, 1);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d direction =
        Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random))
            .normalized();
    points.push_back((1 + 0.05 * gaussian(random)) * direction);
  }
  std::uniform_real_distribution<double> uniform(-2, 2);
  for (int k = 0; k < 400; ++k)
    points.emplace_back(uniform(random), uniform(random), uniform(random));
  for (const Eigen::Vector3d& p : points) {
    double brute = 1e300;
    for (int t = 0; t < sphere.num_triangles(); ++t) {
      brute = std::min(
          brute,
          PointTriangleDistance(p, sphere.positions.col(sphere.triangles(0, t)),
                                sphere.positions.col(sphere.triangles(1, t)),
                                sphere.positions.col(sphere.triangles(2, t))));
    }
    EXPECT_DOUBLE_EQ(distance(p), brute) << p.transpose();
  }
}

// AddedTriangles compares by corner positions alone: renumbering the
// vertices, turning a triangle's corners and writing -0 for 0 add nothing;
// moving a corner adds the triangles at it.
TEST(MeshDistanceTest, AddedTrianglesCompareCornerPositions) {
  const TriangleMesh sphere = Icosphere(2);
  TriangleMesh renumbered;
  const int n = sphere.num_vertices();
  renumbered.positions.resize(3, n);
  for (int v = 0; v < n; ++v)
    renumbered.positions.col(n - 1 - v) = sphere.positions.col(v);
  renumbered.triangles.resize(3, sphere.num_triangles());
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    for (int c = 0; c < 3; ++c)
      renumbered.triangles(c, t) = n - 1 - sphere.triangles((c + 1) % 3, t);
  }
  for (int v = 0; v < n; ++v) {
    for (int i = 0; i < 3; ++i) {
      if (renumbered.positions(i, v) == 0) renumbered.positions(i, v) = -0.0;
    }
  }
  EXPECT_TRUE(AddedTriangles(renumbered, sphere).empty());
  EXPECT_TRUE(AddedTriangles(sphere, renumbered).empty());
  TriangleMesh moved = sphere;
  moved.positions.col(7) *= 1.01;
  std::vector<int> expected;
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    if ((sphere.triangles.col(t).array() == 7).any()) expected.push_back(t);
  }
  EXPECT_EQ(AddedTriangles(moved, sphere), expected);
}

}  // namespace
}  // namespace willmore
