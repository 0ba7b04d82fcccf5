#include "willmore/linearized_operator.h"

#include <gtest/gtest.h>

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
