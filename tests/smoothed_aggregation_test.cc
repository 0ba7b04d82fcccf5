// The smoothed-aggregation V-cycle: a symmetric positive definite
// approximation of A^{-1} whose quality does not depend on the mesh size,
// and the preconditioned minimisation on it.
#include "smoothed_aggregation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bilaplace_preconditioner.h"
#include "test_util.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

using VertexMajor = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// The graph Laplacian of the mesh's edges on the vertices v with v % 3 != 0
// (the others held: their edges add to the degrees only), plus `shift`:
// built here independently of the preconditioner's own assembly.
Eigen::SparseMatrix<double> ShiftedLaplacian(const TriangleMesh& mesh,
                                             double shift) {
  const MeshTopology topology = BuildTopology(mesh);
  std::vector<int> column(mesh.num_vertices(), -1);
  int n = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (v % 3) column[v] = n++;
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (int v = 0; v < topology.num_vertices; ++v) {
    if (column[v] < 0) continue;
    const int degree = topology.ring_offsets[v + 1] - topology.ring_offsets[v];
    entries.emplace_back(column[v], column[v], degree + shift);
    for (int r = topology.ring_offsets[v]; r < topology.ring_offsets[v + 1];
         ++r) {
      const int w = topology.ring_neighbors[r];
      if (column[w] >= 0) entries.emplace_back(column[v], column[w], -1.0);
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

VertexMajor Apply(const SmoothedAggregationMultigrid& b, VertexMajor x) {
  b.ApplyVertexMajor(x.data());
  return x;
}

double Dot(const VertexMajor& u, const VertexMajor& v) {
  return (u.array() * v.array()).sum();
}

TEST(SmoothedAggregationTest, IsSymmetricPositiveDefinite) {
  TriangleMesh mesh = Icosphere(5);  // 10,242 vertices: three levels
  const Eigen::SparseMatrix<double> a = ShiftedLaplacian(mesh, 1e-4);
  const SmoothedAggregationMultigrid b(a);
  ASSERT_TRUE(b.ok());
  EXPECT_GE(b.num_levels(), 3);
  const int n = static_cast<int>(a.rows());
  for (int trial = 0; trial < 3; ++trial) {
    const VertexMajor u = Eigen::MatrixXd::Random(n, 3);
    const VertexMajor v = Eigen::MatrixXd::Random(n, 3);
    const double uBv = Dot(u, Apply(b, v)), Buv = Dot(Apply(b, u), v);
    EXPECT_NEAR(uBv, Buv, 1e-12 * std::abs(uBv));
    EXPECT_GT(Dot(u, Apply(b, u)), 0);
  }
}

// The error propagation of x <- x + B (b - A x) is E = I - B A; its
// spectral radius in A's norm, estimated by power iteration, is the
// V-cycle's convergence factor: below 1 for a positive definite B and,
// for a multigrid, about the same at every size.
double ConvergenceFactor(const Eigen::SparseMatrix<double>& a,
                         const SmoothedAggregationMultigrid& b) {
  const int n = static_cast<int>(a.rows());
  VertexMajor e = Eigen::MatrixXd::Random(n, 3);
  auto energy_norm = [&](const VertexMajor& x) {
    return std::sqrt(Dot(x, VertexMajor(a * Eigen::MatrixXd(x))));
  };
  double factor = 0;
  for (int k = 0; k < 20; ++k) {
    const double before = energy_norm(e);
    const VertexMajor residual = a * Eigen::MatrixXd(e);
    e -= Apply(b, residual);
    factor = energy_norm(e) / before;
    e /= energy_norm(e);
  }
  return factor;
}

TEST(SmoothedAggregationTest, ConvergesAtTheSameRateOnEveryMesh) {
  double smallest = 1, largest = 0;
  for (int levels : {4, 5, 6}) {  // 2,562 to 40,962 vertices
    SCOPED_TRACE(levels);
    const TriangleMesh mesh = Icosphere(levels);
    const Eigen::SparseMatrix<double> a = ShiftedLaplacian(mesh, 1e-4);
    const SmoothedAggregationMultigrid b(a);
    ASSERT_TRUE(b.ok());
    const double factor = ConvergenceFactor(a, b);
    EXPECT_LT(factor, 0.5);
    smallest = std::min(smallest, factor);
    largest = std::max(largest, factor);
  }
  EXPECT_LT(largest - smallest, 0.15);
}

TEST(SmoothedAggregationTest, HierarchyIsLinearInTheMesh) {
  // The exact factor fills in: at 655k vertices it holds 59 nonzeros a row,
  // and more on finer meshes.  The hierarchy's nonzeros a row, each level's
  // matrix and prolongation over a geometric series of levels, are bounded
  // (14 a row here, against A's 4.9).
  std::vector<double> per_row;
  for (int levels : {5, 7}) {  // 6,828 and 109,228 free vertices
    const Eigen::SparseMatrix<double> a =
        ShiftedLaplacian(Icosphere(levels), 1e-4);
    const SmoothedAggregationMultigrid b(a);
    ASSERT_TRUE(b.ok());
    per_row.push_back(double(b.stored_nonzeros()) / a.rows());
    EXPECT_LT(per_row.back(), 3.5 * a.nonZeros() / a.rows());
  }
  EXPECT_LT(per_row[1], 1.1 * per_row[0]);
}

TEST(SmoothedAggregationTest, PreconditionerSolvesApproximately) {
  // BiLaplacePreconditioner on the V-cycle: its solve is B, close to the
  // exact factor's A^{-1} in A's norm.
  TriangleMesh mesh = Icosphere(5);
  PerturbVertices(0.01, 3, &mesh);
  const std::vector<std::pair<int, int>> edges =
      DiamondEdges(WillmoreEnergy(BuildTopology(mesh), EnergyOptions()));
  std::vector<int> free_vertices;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (v % 3) free_vertices.push_back(v);
  }
  const BiLaplacePreconditioner exact(mesh.num_vertices(), edges, free_vertices,
                                      0, 1.0, 1e-4);
  const BiLaplacePreconditioner multigrid(mesh.num_vertices(), edges,
                                          free_vertices, 0, 1.0, 1e-4,
                                          /*multigrid_from_unknowns=*/0);
  ASSERT_TRUE(exact.ok() && multigrid.ok());
  EXPECT_FALSE(exact.uses_multigrid());
  EXPECT_TRUE(multigrid.uses_multigrid());
  const Eigen::SparseMatrix<double> a = ShiftedLaplacian(mesh, 1e-4);
  const int n = static_cast<int>(free_vertices.size());
  const VertexMajor b = Eigen::MatrixXd::Random(n, 3);
  VertexMajor x_exact = b, x_multigrid = b;
  exact.SolveVertexMajor(x_exact.data());
  multigrid.SolveVertexMajor(x_multigrid.data());
  const VertexMajor error = x_multigrid - x_exact;
  const double error_norm = Dot(error, VertexMajor(a * Eigen::MatrixXd(error)));
  const double norm = Dot(x_exact, VertexMajor(a * Eigen::MatrixXd(x_exact)));
  EXPECT_LT(std::sqrt(error_norm / norm), 0.5);
}

TEST(SmoothedAggregationTest, PreconditionedLbfgsOnTheVCycleRoundsTheSphere) {
  // 40,962 vertices, a polar cap of them held on the unit sphere (the
  // round sphere is then still the minimiser): the free ones are above
  // kMultigridFromUnknowns, so Minimize preconditions with the V-cycle, from
  // y = 0 at the start.
  TriangleMesh mesh = NoisyIcosphere(6, 0.003, 2);
  std::vector<char> fixed(mesh.num_vertices(), 0);
  int num_free = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    fixed[v] = mesh.positions(2, v) > 0.9;
    if (fixed[v]) mesh.positions.col(v).normalize();
    num_free += !fixed[v];
  }
  ASSERT_GE(num_free, kMultigridFromUnknowns);
  ASSERT_LT(num_free, mesh.num_vertices());
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  SolverOptions options;
  options.solver = SolverKind::kPreconditionedLbfgs;
  StoppingRules rules;
  rules.max_iterations = 50;
  Eigen::Matrix3Xd x = mesh.positions;
  const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
  // From W 4582, W falls more than 500-fold in 50 iterations (4.9; with
  // the exact factor's metric it was still 5.9 after 150).
  EXPECT_LT(energy.Evaluate(x), energy.Evaluate(mesh.positions) / 500);
  // The first record is the start, unmoved; the last that of the result;
  // the cap stays where it was.
  EXPECT_NEAR(summary.trace.front().W, energy.Evaluate(mesh.positions),
              1e-12 * summary.trace.front().W);
  EXPECT_NEAR(summary.trace.back().W, energy.Evaluate(x),
              1e-12 + 1e-9 * summary.trace.back().W);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (fixed[v]) {
      ASSERT_EQ(x.col(v), mesh.positions.col(v)) << v;
    }
  }
}

}  // namespace
}  // namespace willmore
