// Meshes that cannot be oriented (a Moebius strip, the figure-8 Klein
// bottle): beta is symmetric under reversing the diamond's cycle, so W and
// its gradient need no orientation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "test_util.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_validation.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {
namespace {

// beta of the diamond (k, j, l, i) straight from the formula of the paper
// with unit edge vectors: cos beta = <A,C><B,D> - <A,B><C,D> - <B,C><D,A>.
double Beta(const Eigen::Vector3d& k, const Eigen::Vector3d& j,
            const Eigen::Vector3d& l, const Eigen::Vector3d& i) {
  const Eigen::Vector3d A = (j - k).normalized(), B = (l - j).normalized(),
                        C = (i - l).normalized(), D = (k - i).normalized();
  const double c =
      A.dot(C) * B.dot(D) - A.dot(B) * C.dot(D) - B.dot(C) * D.dot(A);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// W under the fixed-boundary convention from the triangles alone: every
// interior edge's beta, from its two opposite vertices, counted at each of
// its ends that is an interior vertex, minus 2 pi per interior vertex.
double IndependentW(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> opposite;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.triangles(c, t), b = mesh.triangles((c + 1) % 3, t);
      opposite[{std::min(a, b), std::max(a, b)}].push_back(
          mesh.triangles((c + 2) % 3, t));
    }
  }
  std::vector<char> boundary(mesh.num_vertices(), 0);
  for (const auto& [edge, thirds] : opposite) {
    if (thirds.size() == 1) boundary[edge.first] = boundary[edge.second] = 1;
  }
  double W = 0;
  for (const auto& [edge, thirds] : opposite) {
    if (thirds.size() != 2) continue;
    const auto p = [&](int v) {
      return Eigen::Vector3d(mesh.positions.col(v));
    };
    const double beta =
        Beta(p(thirds[0]), p(edge.second), p(thirds[1]), p(edge.first));
    W += beta *
         ((boundary[edge.first] ? 0 : 1) + (boundary[edge.second] ? 0 : 1));
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!boundary[v]) W -= 2 * M_PI;
  }
  return W;
}

double WorstGradientError(const TriangleMesh& mesh) {
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions{});
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(mesh.positions, &gradient);
  const double h = 1e-6;
  double worst = 0;
  for (int v = 0; v < mesh.num_vertices(); v += 3) {
    for (int c = 0; c < 3; ++c) {
      Eigen::Matrix3Xd plus = mesh.positions, minus = mesh.positions;
      plus(c, v) += h;
      minus(c, v) -= h;
      const double fd =
          (energy.Evaluate(plus) - energy.Evaluate(minus)) / (2 * h);
      worst = std::max(
          worst, std::abs(fd - gradient(c, v)) / std::max(1.0, std::abs(fd)));
    }
  }
  return worst;
}

TEST(NonOrientableTest, MoebiusStripTopology) {
  const TriangleMesh strip = MoebiusStrip(24, 4, 0.3);
  const MeshTopology topology = BuildTopology(strip);
  EXPECT_FALSE(topology.consistently_oriented);
  // One boundary loop, twice round: 2 x 24 vertices.
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  EXPECT_EQ(topology.boundary_loops[0].size(), 48u);
  // Euler characteristic 0.
  EXPECT_EQ(strip.num_vertices() - topology.num_edges() + strip.num_triangles(),
            0);
  // Each ring lists every neighbour once (a boundary ring starts and ends
  // at its two boundary neighbours).
  const std::vector<std::vector<int>> neighbours =
      VertexNeighbours(strip.triangles, strip.num_vertices());
  for (int v = 0; v < strip.num_vertices(); ++v) {
    std::vector<int> ring(
        topology.ring_neighbors.begin() + topology.ring_offsets[v],
        topology.ring_neighbors.begin() + topology.ring_offsets[v + 1]);
    std::sort(ring.begin(), ring.end());
    EXPECT_EQ(ring, neighbours[v]) << v;
  }
  // An oriented mesh still reads as one.
  EXPECT_TRUE(BuildTopology(Icosphere(1)).consistently_oriented);
}

TEST(NonOrientableTest, KleinBottleIsClosedWithEulerCharacteristicZero) {
  const TriangleMesh klein = KleinBottle(3, 24, 12);
  const MeshTopology topology = BuildTopology(klein);
  EXPECT_FALSE(topology.consistently_oriented);
  EXPECT_TRUE(topology.is_closed());
  EXPECT_EQ(klein.num_vertices() - topology.num_edges() + klein.num_triangles(),
            0);
}

TEST(NonOrientableTest, MoebiusEnergyMatchesAnIndependentSumOverDiamonds) {
  const TriangleMesh strip = MoebiusStrip(24, 4, 0.3);
  const WillmoreEnergy energy(BuildTopology(strip), EnergyOptions{});
  const double W = energy.Evaluate(strip.positions);
  EXPECT_GT(W, 1);
  EXPECT_NEAR(W, IndependentW(strip), 1e-10 * W);
  // The Klein bottle is closed: every vertex counts.
  const TriangleMesh klein = KleinBottle(3, 24, 12);
  const WillmoreEnergy closed(BuildTopology(klein), EnergyOptions{});
  EXPECT_NEAR(closed.Evaluate(klein.positions), IndependentW(klein),
              1e-10 * IndependentW(klein));
}

TEST(NonOrientableTest, GradientMatchesCentralDifferences) {
  EXPECT_LT(WorstGradientError(MoebiusStrip(24, 4, 0.3)), 1e-6);
  EXPECT_LT(WorstGradientError(KleinBottle(3, 24, 12)), 1e-6);
}

TEST(NonOrientableTest, FilesKeepEveryFaceAsItCame) {
  const std::string folder = testing::MakeTemporaryFolder();
  const TriangleMesh strip = MoebiusStrip(16, 3, 0.3);
  WriteMesh(folder + "/strip.off", strip);
  MeshRepairReport report;
  const TriangleMesh read = ReadMesh(folder + "/strip.off", {}, &report);
  EXPECT_EQ(read.triangles, strip.triangles);
  EXPECT_EQ(report.non_orientable_components, 1);
  EXPECT_EQ(report.flipped_faces, 0);
}

TEST(NonOrientableTest, AnOrientableMeshWithFlippedFacesIsReoriented) {
  const std::string folder = testing::MakeTemporaryFolder();
  TriangleMesh sphere = Icosphere(1);
  const Eigen::Matrix3Xi original = sphere.triangles;
  for (int t : {3, 17, 40})
    std::swap(sphere.triangles(1, t), sphere.triangles(2, t));
  WriteMesh(folder + "/flipped.off", sphere);
  MeshRepairReport report;
  const TriangleMesh read = ReadMesh(folder + "/flipped.off", {}, &report);
  EXPECT_EQ(report.flipped_faces, 3);
  EXPECT_EQ(report.non_orientable_components, 0);
  // The minority was flipped back: the faces are the icosphere's again.
  EXPECT_EQ(read.triangles, original);
  EXPECT_TRUE(BuildTopology(read).consistently_oriented);
  // In memory too.
  const TriangleMesh checked = CheckTriangleMesh(sphere, "sphere");
  EXPECT_EQ(checked.triangles, original);
}

}  // namespace
}  // namespace willmore
