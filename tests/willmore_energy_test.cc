#include "willmore/willmore_energy.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_util.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

double Energy(const TriangleMesh& mesh,
              BoundaryMode mode = BoundaryMode::kFixed) {
  EnergyOptions options;
  options.boundary = mode;
  return WillmoreEnergy(BuildTopology(mesh), options).Evaluate(mesh.positions);
}

// A planar annulus between radii 1 and 2, bent out of the plane and
// perturbed: a mesh with two boundary loops and interior vertices.
TriangleMesh Annulus(int rings, int sectors, unsigned seed) {
  TriangleMesh mesh;
  mesh.positions.resize(3, (rings + 1) * sectors);
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s < sectors; ++s) {
      const double radius = 1 + double(r) / rings,
                   angle = 2 * M_PI * s / sectors;
      mesh.positions.col(r * sectors + s) =
          Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle),
                          0.3 * radius * radius);
    }
  }
  mesh.triangles.resize(3, 2 * rings * sectors);
  int f = 0;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < sectors; ++s) {
      const int a = r * sectors + s, b = r * sectors + (s + 1) % sectors;
      const int c = b + sectors, d = a + sectors;
      mesh.triangles.col(f++) = Eigen::Vector3i(a, b, c);
      mesh.triangles.col(f++) = Eigen::Vector3i(a, c, d);
    }
  }
  PerturbVertices(0.05, seed, &mesh);
  return mesh;
}

// A bumpy disk: a fanned octagon subdivided twice and perturbed.
TriangleMesh BumpyDisk(unsigned seed) {
  TriangleMesh mesh =
      SubdivideMidpoint(SubdivideMidpoint(RegularPolygonFan(8)));
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.positions.col(v);
    mesh.positions(2, v) = 0.4 * (p.x() * p.x() - 0.5 * p.y() * p.y());
  }
  PerturbVertices(0.03, seed, &mesh);
  return mesh;
}

TEST(WillmoreEnergyTest, PlatonicSolidsHaveZeroEnergy) {
  EXPECT_NEAR(Energy(Icosahedron()), 0, 1e-12);
  EXPECT_NEAR(Energy(Octahedron()), 0, 1e-12);
}

TEST(WillmoreEnergyTest, ProjectedIcosphereHasZeroEnergy) {
  for (int levels : {1, 2, 3, 4}) {
    const TriangleMesh mesh = Icosphere(levels);
    const double W = Energy(mesh);
    EXPECT_LT(std::abs(W), 1e-9) << "levels " << levels;
  }
}

// Flat 1-to-4 splits of the icosahedron: W = 4 pi after one, 12 pi after two.
TEST(WillmoreEnergyTest, FlatSplitsOfIcosahedron) {
  const TriangleMesh once = SubdivideMidpoint(Icosahedron());
  EXPECT_NEAR(Energy(once), 4 * M_PI, 1e-9);
  EXPECT_NEAR(Energy(SubdivideMidpoint(once)), 12 * M_PI, 1e-9);
}

TEST(WillmoreEnergyTest, TriangulatedCubeIsCocircularWithZeroEnergy) {
  const TriangleMesh cube = TriangulatedCube();
  const WillmoreEnergy energy(BuildTopology(cube), EnergyOptions());
  Eigen::Matrix3Xd gradient;
  EXPECT_NEAR(energy.Evaluate(cube.positions, &gradient), 0, 1e-12);
  EXPECT_TRUE(gradient.allFinite());
  const EnergyStatistics statistics = energy.Statistics(cube.positions);
  EXPECT_GE(statistics.cocircular_edges, 6);  // the face diagonals
  EXPECT_NEAR(statistics.min_beta, 0, 1e-12);
}

// 2 sum_e beta - 2 pi |V| for a closed mesh, straight from the diamonds.
TEST(WillmoreEnergyTest, ClosedMeshFormula) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.05, 11, &mesh);
  const MeshTopology topology = BuildTopology(mesh);
  double sum = 0;
  for (const Diamond& d : topology.diamonds) {
    sum += DiamondAngle(mesh.positions.col(d.k()), mesh.positions.col(d.j()),
                        mesh.positions.col(d.l()), mesh.positions.col(d.i()));
  }
  EXPECT_NEAR(Energy(mesh), 2 * sum - 2 * M_PI * mesh.num_vertices(), 1e-9);
}

// W_v >= 0 at every vertex (Bobenko's theorem), and W is their sum.
TEST(WillmoreEnergyTest, VertexEnergiesAreNonNegativeAndSumToW) {
  for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
    const TriangleMesh mesh = Annulus(4, 16, 5);
    EnergyOptions options;
    options.boundary = mode;
    const WillmoreEnergy energy(BuildTopology(mesh), options);
    const Eigen::VectorXd vertex = energy.VertexEnergies(mesh.positions);
    const Eigen::VectorXd infinite =
        energy.InfiniteVertexEnergies(mesh.positions);
    EXPECT_GE(vertex.minCoeff(), -1e-12);
    EXPECT_GE(infinite.minCoeff(), -1e-12);
    EXPECT_NEAR(vertex.sum() + infinite.sum(), energy.Evaluate(mesh.positions),
                1e-9);
  }
}

class MoebiusInvarianceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sphere_ = Icosphere(2);
    PerturbVertices(0.08, 21, &sphere_);
    disk_ = BumpyDisk(4);
  }
  static void Expect(const TriangleMesh& a, const TriangleMesh& b,
                     BoundaryMode mode) {
    const double Wa = Energy(a, mode), Wb = Energy(b, mode);
    EXPECT_GT(Wa, 1);
    EXPECT_NEAR(Wb, Wa, 1e-10 * Wa);
  }
  TriangleMesh sphere_, disk_;
};

TEST_F(MoebiusInvarianceTest, Inversion) {
  const Eigen::Vector3d centre(2.5, -1.2, 0.7);  // off both meshes
  for (TriangleMesh* mesh : {&sphere_, &disk_}) {
    TriangleMesh inverted = *mesh;
    for (int v = 0; v < mesh->num_vertices(); ++v) {
      const Eigen::Vector3d d = mesh->positions.col(v) - centre;
      inverted.positions.col(v) = centre + 2.0 * d / d.squaredNorm();
    }
    Expect(*mesh, inverted, BoundaryMode::kFixed);
  }
}

TEST_F(MoebiusInvarianceTest, Scaling) {
  for (double scale : {1e3, 1e-3}) {
    for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
      for (TriangleMesh* mesh : {&sphere_, &disk_}) {
        TriangleMesh scaled = *mesh;
        scaled.positions *= scale;
        Expect(*mesh, scaled, mode);
      }
    }
  }
}

TEST_F(MoebiusInvarianceTest, RigidMotion) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, -0.5, 0.8).normalized())
          .toRotationMatrix();
  const Eigen::Vector3d shift(3, -7, 11);
  for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
    for (TriangleMesh* mesh : {&sphere_, &disk_}) {
      TriangleMesh moved = *mesh;
      moved.positions = (rotation * mesh->positions).colwise() + shift;
      Expect(*mesh, moved, mode);
    }
  }
}

// A torus of revolution on its curvature-line grid: W/2 approximates
// pi^2 R^2 / (r sqrt(R^2 - r^2)), within 1% at 40 x 120.
TEST(WillmoreEnergyTest, TorusOfRevolutionConverges) {
  for (const auto& [R, r] :
       {std::pair{1.0, 0.25}, std::pair{1.0, 1 / std::sqrt(2.0)},
        std::pair{2.0, 0.5}}) {
    const double exact = M_PI * M_PI * R * R / (r * std::sqrt(R * R - r * r));
    const double coarse = Energy(TorusOfRevolution(R, r, 20, 60)) / 2;
    const double fine = Energy(TorusOfRevolution(R, r, 40, 120)) / 2;
    EXPECT_LT(std::abs(fine - exact), 0.01 * exact) << "R " << R << " r " << r;
    EXPECT_LT(std::abs(fine - exact), std::abs(coarse - exact))
        << "R " << R << " r " << r;
  }
}

TEST(WillmoreEnergyTest, PlanarHexagonFreeBoundaryHasZeroEnergy) {
  const TriangleMesh hexagon = RegularPolygonFan(6);
  EXPECT_NEAR(Energy(hexagon, BoundaryMode::kFree), 0, 1e-12);
  EXPECT_NEAR(Energy(hexagon, BoundaryMode::kFixed), 0, 1e-12);
}

// Closing the boundary with a real vertex far away approximates the vertex
// at infinity of the free boundary, with an error that falls like 1/distance.
TEST(WillmoreEnergyTest, FreeBoundaryMatchesFarVertex) {
  for (const TriangleMesh& mesh : {BumpyDisk(8), Annulus(3, 12, 9)}) {
    const double free = Energy(mesh, BoundaryMode::kFree);
    EXPECT_GT(free, 1);
    double error[2];
    for (int e = 0; e < 2; ++e) {
      const double distance = e == 0 ? 1e6 : 1e7;
      const Eigen::Vector3d far =
          Eigen::Vector3d(0.3, 0.4, std::sqrt(0.75)) * distance;
      // The annulus has two loops: one far vertex each, on opposite sides.
      TriangleMesh closed = testing::CloseLoopsWithVertex(mesh, far);
      const int loops = closed.num_vertices() - mesh.num_vertices();
      for (int l = 1; l < loops; ++l)
        closed.positions.col(mesh.num_vertices() + l) *= -1;
      error[e] = std::abs(Energy(closed) - free);
    }
    EXPECT_LT(error[1], 1e-5);
    EXPECT_LT(error[1], 1e-7 * free);
    EXPECT_GT(error[0], 5 * error[1]);  // first-order convergence
  }
}

class GradientTest : public ::testing::TestWithParam<int> {};

TEST_P(GradientTest, MatchesFiniteDifferences) {
  TriangleMesh mesh;
  EnergyOptions options;
  switch (GetParam()) {
    case 0:  // closed
      mesh = Icosphere(1);
      PerturbVertices(0.1, 2, &mesh);
      break;
    case 1:  // fixed boundary
      mesh = BumpyDisk(3);
      options.boundary = BoundaryMode::kFixed;
      break;
    case 2:  // free boundary
      mesh = BumpyDisk(3);
      options.boundary = BoundaryMode::kFree;
      break;
    case 3:  // mixed: inner loop free, outer fixed
      mesh = Annulus(3, 10, 4);
      options.free_loops = {true, false};
      break;
  }
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  // Stay away from the cone points beta ~ 0 where no derivative exists.
  ASSERT_EQ(energy.Statistics(mesh.positions).cocircular_edges, 0);
  ASSERT_GT(energy.Statistics(mesh.positions).min_beta, 1e-3);
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(mesh.positions, &gradient);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
      mesh.positions.data(), mesh.positions.size());
  auto f = [&](const Eigen::VectorXd& y) {
    return energy.Evaluate(
        Eigen::Map<const Eigen::Matrix3Xd>(y.data(), 3, mesh.num_vertices()));
  };
  const Eigen::VectorXd numeric = testing::CentralDifferences(f, x, 1e-6);
  const Eigen::VectorXd analytic =
      Eigen::Map<const Eigen::VectorXd>(gradient.data(), gradient.size());
  EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm());
  // Also entry by entry, relative to the whole gradient.
  EXPECT_LT((analytic - numeric).lpNorm<Eigen::Infinity>(),
            1e-6 * numeric.lpNorm<Eigen::Infinity>());
  // And the value it goes with.
  EXPECT_NEAR(energy.Evaluate(mesh.positions, &gradient),
              energy.Evaluate(mesh.positions), 1e-12);
}

std::string BoundaryCaseName(const ::testing::TestParamInfo<int>& info) {
  static const char* const kNames[] = {"Closed", "Fixed", "Free", "Mixed"};
  return kNames[info.param];
}

INSTANTIATE_TEST_SUITE_P(AllBoundaryModes, GradientTest,
                         ::testing::Values(0, 1, 2, 3), BoundaryCaseName);

TEST(WillmoreEnergyTest, FixedBoundaryCountsInteriorVerticesOnly) {
  const TriangleMesh mesh = BumpyDisk(2);
  const MeshTopology topology = BuildTopology(mesh);
  const WillmoreEnergy energy(topology, EnergyOptions());
  EXPECT_EQ(energy.boundary(), BoundaryMode::kFixed);
  const Eigen::VectorXd vertex = energy.VertexEnergies(mesh.positions);
  double interior = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (topology.is_boundary_vertex(v)) {
      EXPECT_EQ(vertex[v], 0);
    } else {
      // W_v from the ring: sum of beta over the edges at v, minus 2 pi.
      double sum = 0;
      for (const Diamond& d : topology.diamonds) {
        if (d.i() == v || d.j() == v) {
          sum += DiamondAngle(
              mesh.positions.col(d.k()), mesh.positions.col(d.j()),
              mesh.positions.col(d.l()), mesh.positions.col(d.i()));
        }
      }
      EXPECT_NEAR(vertex[v], sum - 2 * M_PI, 1e-12);
      interior += sum - 2 * M_PI;
    }
  }
  EXPECT_NEAR(energy.Evaluate(mesh.positions), interior, 1e-10);
}

TEST(WillmoreEnergyTest, GaussCurvatureSumsToEulerCharacteristic) {
  TriangleMesh sphere = Icosphere(2);
  PerturbVertices(0.05, 1, &sphere);
  EXPECT_NEAR(GaussCurvature(sphere).sum(), 4 * M_PI, 1e-10);
  EXPECT_NEAR(GaussCurvature(TorusOfRevolution(1, 0.3, 10, 20)).sum(), 0,
              1e-10);
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// The batched SIMD loop against the scalar reference kernel, and the
// energy alone against the energy with its gradient, bit for bit.
TEST(WillmoreEnergyTest, BatchedKernelMatchesScalarReference) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.05, 17, &mesh);
  // One exactly cocircular diamond: a singular lane inside a batch.
  const TriangleMesh cube = TriangulatedCube();
  for (const TriangleMesh* m :
       {static_cast<const TriangleMesh*>(&mesh), &cube}) {
    const MeshTopology topology = BuildTopology(*m);
    const WillmoreEnergy energy(topology, EnergyOptions());
    Eigen::Matrix3Xd gradient;
    const double with_gradient = energy.Evaluate(m->positions, &gradient);
    EXPECT_EQ(with_gradient, energy.Evaluate(m->positions));
    Eigen::Matrix3Xd reference = Eigen::Matrix3Xd::Zero(3, m->num_vertices());
    double sum = 0;
    for (const Diamond& d : topology.diamonds) {
      Eigen::Vector3d p[4], g[4];
      for (int s = 0; s < 4; ++s) p[s] = m->positions.col(d.cycle[s]);
      const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
      double beta;
      if (DiamondAngleAndGradient(points, kDefaultSingularSinBeta, &beta, g)) {
        for (int s = 0; s < 4; ++s) reference.col(d.cycle[s]) += 2 * g[s];
      }
      sum += beta;
    }
    EXPECT_NEAR(with_gradient, 2 * sum - 2 * M_PI * m->num_vertices(), 1e-10);
    EXPECT_LT((gradient - reference).norm(), 1e-12 * (1 + reference.norm()));
  }
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// Two threads: the same energy and gradient to roundoff as one, and the
// same bits on every call.
TEST(WillmoreEnergyTest, ThreadedEvaluationMatchesAndIsDeterministic) {
  TriangleMesh mesh = Icosphere(6);  // 122,880 diamonds: enough for 2 threads
  PerturbVertices(1e-3, 9, &mesh);
  const MeshTopology topology = BuildTopology(mesh);
  EnergyOptions one, two;
  two.num_threads = 2;
  const WillmoreEnergy serial(topology, one), threaded(topology, two);
  Eigen::Matrix3Xd g1, g2, g3;
  const double W1 = serial.Evaluate(mesh.positions, &g1);
  const double W2 = threaded.Evaluate(mesh.positions, &g2);
  const double W3 = threaded.Evaluate(mesh.positions, &g3);
  EXPECT_NEAR(W2, W1, 1e-11 * W1);
  EXPECT_LT((g2 - g1).norm(), 1e-12 * g1.norm());
  EXPECT_EQ(W2, W3);
  EXPECT_EQ(g2, g3);
  EXPECT_EQ(threaded.Evaluate(mesh.positions), W2);
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// h_r(beta) of diamond_angle.h, written out independently.
double SmoothedAngle(double beta, double r) {
  return beta < r ? 3 * r / 8 + 3 * beta * beta / (4 * r) -
                        std::pow(beta, 4) / (8 * std::pow(r, 3))
                  : beta;
}

TEST(KinkSmoothingTest, BetaOverSinBetaSeriesMatchesTheQuotient) {
  for (double beta : {1e-8, 1e-4, 1e-2, 0.1, 0.3, kMaxKinkRadius}) {
    const double exact = beta / std::sin(beta);
    EXPECT_NEAR(internal::BetaOverSinBeta(1 - std::cos(beta)), exact,
                4e-16 * exact)
        << beta;
  }
}

// The curvature-line torus: every quad an isosceles trapezoid, so every
// diagonal's diamond is exactly cocircular (beta = 0, a cone point).
TriangleMesh CocircularTorus() { return TorusOfRevolution(3, 1, 8, 12); }

TEST(KinkSmoothingTest, EnergyIsTheSumOfSmoothedAngles) {
  for (double noise : {0.0, 0.02}) {
    TriangleMesh mesh = CocircularTorus();
    if (noise > 0) PerturbVertices(noise, 5, &mesh);
    const MeshTopology topology = BuildTopology(mesh);
    EnergyOptions options;
    options.kink_radius = 0.2;
    const WillmoreEnergy energy(topology, options);
    double sum = 0;
    int smoothed = 0;
    for (const Diamond& d : topology.diamonds) {
      const Eigen::Matrix3Xd& x = mesh.positions;
      const double beta = DiamondAngle(x.col(d.cycle[0]), x.col(d.cycle[1]),
                                       x.col(d.cycle[2]), x.col(d.cycle[3]));
      sum += SmoothedAngle(beta, options.kink_radius);
      smoothed += beta < options.kink_radius;
    }
    EXPECT_GT(smoothed, 0);
    EXPECT_LT(smoothed, static_cast<int>(topology.diamonds.size()));
    EXPECT_NEAR(energy.Evaluate(mesh.positions),
                2 * sum - 2 * M_PI * mesh.num_vertices(), 1e-10)
        << noise;
  }
}

TEST(KinkSmoothingTest, GradientMatchesCentralDifferences) {
  TriangleMesh mesh = CocircularTorus();
  PerturbVertices(0.02, 5, &mesh);
  EnergyOptions options;
  options.kink_radius = 0.2;
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(mesh.positions, &gradient);
  const double step = 1e-6;
  double largest_error = 0;
  for (int v = 0; v < mesh.num_vertices(); v += 7) {
    for (int c = 0; c < 3; ++c) {
      Eigen::Matrix3Xd plus = mesh.positions, minus = mesh.positions;
      plus(c, v) += step;
      minus(c, v) -= step;
      const double differenced =
          (energy.Evaluate(plus) - energy.Evaluate(minus)) / (2 * step);
      largest_error =
          std::max(largest_error, std::abs(differenced - gradient(c, v)));
    }
  }
  EXPECT_LT(largest_error, 1e-7 * gradient.cwiseAbs().maxCoeff());
}

// At an exact cone point h_r has zero slope, as the singular rule gives
// beta: the two gradients agree, while the smoothed energy exceeds W by
// 3 r / 8 for each cocircular diamond, counted at its two ends.
TEST(KinkSmoothingTest, AtConePointsTheGradientIsTheSingularRules) {
  const TriangleMesh mesh = CocircularTorus();
  const MeshTopology topology = BuildTopology(mesh);
  EnergyOptions smoothed_options;
  smoothed_options.kink_radius = 0.1;
  const WillmoreEnergy plain(topology, EnergyOptions());
  const WillmoreEnergy smoothed(topology, smoothed_options);
  Eigen::Matrix3Xd plain_gradient, smoothed_gradient;
  const double W = plain.Evaluate(mesh.positions, &plain_gradient);
  const double W_smoothed =
      smoothed.Evaluate(mesh.positions, &smoothed_gradient);
  const int cocircular = plain.Statistics(mesh.positions).cocircular_edges;
  EXPECT_EQ(cocircular, 8 * 12);
  EXPECT_NEAR(W_smoothed - W,
              2 * cocircular * 3 * smoothed_options.kink_radius / 8, 1e-10);
  EXPECT_LT((smoothed_gradient - plain_gradient).norm(),
            1e-6 * plain_gradient.norm());
  EXPECT_GT(plain_gradient.norm(), 1e-3);
}

}  // namespace
}  // namespace willmore
