#include "willmore/linearized_operator.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>

#include "willmore/semi_implicit.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

void ExpectOperatorReproducesGradient(const TriangleMesh& mesh,
                                      const EnergyOptions& options) {
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(mesh.positions, &gradient);
  const Eigen::SparseMatrix<double> K =
      LinearizedOperator(energy, mesh.positions);
  ASSERT_EQ(K.rows(), mesh.num_vertices());
  // K X = grad W, row by row (X is n x 3).
  const Eigen::MatrixXd KX = K * mesh.positions.transpose();
  const Eigen::MatrixXd expected = gradient.transpose();
  EXPECT_LT((KX - expected).norm(), 1e-12 * (1 + expected.norm()));
  // K 1 = 0.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(mesh.num_vertices());
  EXPECT_LT((K * ones).norm(), 1e-12 * K.norm());
  // Measured, not assumed: each diamond's 4 x 4 block of Equation (1)'s
  // coefficients is symmetric with zero column sums, so K = K^T to
  // roundoff.  (The issue that specified K expected a non-symmetric
  // matrix; this assertion records what the printed formula gives.)
  const Eigen::SparseMatrix<double> Kt = K.transpose();
  EXPECT_LT((K - Kt).norm(), 1e-12 * K.norm());
}

TEST(LinearizedOperatorTest, ClosedMesh) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.05, 3, &mesh);
  ExpectOperatorReproducesGradient(mesh, EnergyOptions());
}

TEST(LinearizedOperatorTest, FixedAndFreeBoundary) {
  TriangleMesh disk =
      SubdivideMidpoint(SubdivideMidpoint(RegularPolygonFan(7)));
  PerturbVertices(0.05, 8, &disk);
  for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
    EnergyOptions options;
    options.boundary = mode;
    ExpectOperatorReproducesGradient(disk, options);
  }
}

// Singular diamonds contribute nothing, so K stays finite on the cube.
TEST(LinearizedOperatorTest, CocircularDiamondsDropOut) {
  const TriangleMesh cube = TriangulatedCube();
  const WillmoreEnergy energy(BuildTopology(cube), EnergyOptions());
  const Eigen::SparseMatrix<double> K =
      LinearizedOperator(energy, cube.positions);
  for (int k = 0; k < K.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it) {
      EXPECT_TRUE(std::isfinite(it.value()));
    }
  }
}

// From 20,000 free vertices kLdlt factorises a positive definite system
// with CHOLMOD's supernodal LL^T (supernodal_cholesky.h): on a sphere with
// little noise and a small dt the step agrees with the conjugate
// gradients'.  With much noise I/dt + K is indefinite, the supernodal
// factorisation refuses it, and Eigen's LDL^T takes over: the step solves
// (I/dt + K) dX = -grad W on the free rows, with K assembled on its own by
// LinearizedOperator.  The last 20,481 vertices of the 40,962 are free
// (level 6's midpoints): just above the threshold, so that the LDL^T stays
// cheap.
TEST(SemiImplicitStepperTest, LargeSystemsFactoriseWithEitherCholesky) {
  for (const double noise : {0.002, 0.05}) {
    SCOPED_TRACE(noise);
    TriangleMesh mesh = Icosphere(6);
    PerturbVertices(noise, 3, &mesh);
    const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
    std::vector<char> fixed(mesh.num_vertices(), 0);
    for (int v = 0; v < mesh.num_vertices() - 20481; ++v) fixed[v] = 1;
    SemiImplicitStepper ldlt(energy, fixed, SemiImplicitLinearSolver::kLdlt);
    const double dt = noise < 0.01 ? 1e-5 : 10;
    Eigen::Matrix3Xd stepped;
    double seconds = 0;
    ASSERT_TRUE(ldlt.Step(mesh.positions, dt, &stepped, &seconds));
    if (noise < 0.01) {
      SemiImplicitStepper cg(energy, fixed,
                             SemiImplicitLinearSolver::kConjugateGradient);
      Eigen::Matrix3Xd expected;
      ASSERT_TRUE(cg.Step(mesh.positions, dt, &expected, &seconds));
      EXPECT_LT((stepped - expected).norm(),
                1e-7 * (expected - mesh.positions).norm());
      continue;
    }
    const Eigen::MatrixXd dx = (stepped - mesh.positions).transpose();
    Eigen::Matrix3Xd gradient;
    energy.Evaluate(mesh.positions, &gradient);
    const Eigen::SparseMatrix<double> K =
        LinearizedOperator(energy, mesh.positions);
    const Eigen::MatrixXd residual =
        dx / dt + K * dx + Eigen::MatrixXd(gradient.transpose());
    double free_residual = 0, free_gradient = 0;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (fixed[v]) {
        EXPECT_EQ(dx.row(v).norm(), 0);
        continue;
      }
      free_residual += residual.row(v).squaredNorm();
      free_gradient += gradient.col(v).squaredNorm();
    }
    EXPECT_LT(std::sqrt(free_residual), 1e-8 * std::sqrt(free_gradient));
  }
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// Found by tests/fuzz/energy_fuzzer.cc: a planar fan with collinear points
// and two nearly folded diamonds (beta ~ pi, sin beta ~ 1e-6), where the
// gradient is a small difference of terms of order 1/sin beta.  K X must
// still match it to roundoff of those terms.
TEST(LinearizedOperatorTest, FoldedFanFoundByTheFuzzer) {
  TriangleMesh mesh;
  mesh.positions.resize(3, 4);
  mesh.positions.col(0) << 0.09375, 0, 0;
  mesh.positions.col(1) << 244, 0, 0.65625;
  mesh.positions.col(2) << 0, 0, 0;
  mesh.positions.col(3) << 0.578125, 0, 0;
  mesh.triangles.resize(3, 3);
  mesh.triangles.col(0) << 0, 3, 1;
  mesh.triangles.col(1) << 2, 0, 1;
  mesh.triangles.col(2) << 3, 2, 1;
  EnergyOptions options;
  options.boundary = BoundaryMode::kFree;
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(mesh.positions, &gradient);
  const Eigen::SparseMatrix<double> K =
      LinearizedOperator(energy, mesh.positions);
  const Eigen::MatrixXd KX = K * mesh.positions.transpose();
  double terms = 1;
  DiamondAngleDerivative d;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    Eigen::Vector3d p[4];
    for (int m = 0; m < 4; ++m)
      p[m] = mesh.positions.col(term.diamond.cycle[m]);
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleAndDerivative(points, energy.singular_sin_threshold(), &d);
    terms +=
        term.weight * d.coefficients.cwiseAbs().sum() * mesh.positions.norm();
  }
  EXPECT_LT((KX - Eigen::MatrixXd(gradient.transpose())).norm(), 1e-12 * terms);
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// I + L (L the graph Laplacian of an icosphere): symmetric positive definite.
Eigen::SparseMatrix<double> ShiftedLaplacian(int levels) {
  const MeshTopology topology = BuildTopology(Icosphere(levels));
  std::vector<Eigen::Triplet<double>> entries;
  for (int v = 0; v < topology.num_vertices; ++v) {
    const int degree = topology.ring_offsets[v + 1] - topology.ring_offsets[v];
    entries.emplace_back(v, v, 1.0 + degree);
    for (int r = topology.ring_offsets[v]; r < topology.ring_offsets[v + 1];
         ++r) {
      entries.emplace_back(v, topology.ring_neighbors[r], -1.0);
    }
  }
  Eigen::SparseMatrix<double> A(topology.num_vertices, topology.num_vertices);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

TEST(ThreeColumnConjugateGradientTest, MatchesAFactorisation) {
  // Level 3 runs on one thread, level 7 (163,842 rows) on two.
  for (int levels : {3, 7}) {
    const Eigen::SparseMatrix<double> A = ShiftedLaplacian(levels);
    // A seeded right-hand side: the same test on every machine and run.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::MatrixXd b(A.rows(), 3);
    for (Eigen::Index k = 0; k < b.size(); ++k) b.data()[k] = u(rng);
    b.col(2).setZero();  // a column that is solved from the start
    Eigen::MatrixXd x;
    ASSERT_TRUE(ThreeColumnConjugateGradient(A, b, 1e-12, 500, &x));
    // The residual through Eigen's own product, column by column.
    for (int c = 0; c < 2; ++c) {
      const Eigen::VectorXd r = A * x.col(c) - b.col(c);
      EXPECT_LT(r.norm(), 1e-11 * b.col(c).norm()) << levels;
    }
    if (levels == 3) {
      const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
      const Eigen::MatrixXd expected = ldlt.solve(b);
      EXPECT_LT((x - expected).norm(), 1e-9 * expected.norm());
    }
    EXPECT_EQ(x.col(2).norm(), 0);
  }
  // Indefinite: refused rather than answered.
  Eigen::SparseMatrix<double> indefinite = ShiftedLaplacian(2);
  indefinite.coeffRef(0, 0) = -5;
  Eigen::MatrixXd x;
  EXPECT_FALSE(ThreeColumnConjugateGradient(
      indefinite, Eigen::MatrixXd::Ones(indefinite.rows(), 3), 1e-12, 500, &x));
}

TEST(SemiImplicitStepperTest, ConjugateGradientStepMatchesLdlt) {
  TriangleMesh mesh = Icosphere(3);
  PerturbVertices(0.01, 2, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  SemiImplicitStepper cg(energy, fixed,
                         SemiImplicitLinearSolver::kConjugateGradient);
  SemiImplicitStepper ldlt(energy, fixed, SemiImplicitLinearSolver::kLdlt);
  Eigen::Matrix3Xd a, b;
  double seconds = 0;
  ASSERT_TRUE(cg.Step(mesh.positions, 1e-3, &a, &seconds));
  ASSERT_TRUE(ldlt.Step(mesh.positions, 1e-3, &b, &seconds));
  EXPECT_LT((a - b).norm(), 1e-8 * (b - mesh.positions).norm());
}

}  // namespace
}  // namespace willmore
