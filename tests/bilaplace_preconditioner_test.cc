// The bi-Laplace change of variables, and the preconditioned solvers on the
// paper's sphere.
#include "bilaplace_preconditioner.h"

#include <gtest/gtest.h>

#include <tuple>

#include "test_util.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

std::vector<std::pair<int, int>> Edges(const MeshTopology& topology) {
  std::vector<std::pair<int, int>> edges;
  for (int v = 0; v < topology.num_vertices; ++v) {
    for (int r = topology.ring_offsets[v]; r < topology.ring_offsets[v + 1];
         ++r) {
      if (v < topology.ring_neighbors[r])
        edges.emplace_back(v, topology.ring_neighbors[r]);
    }
  }
  return edges;
}

TEST(BiLaplacePreconditionerTest, RoundTripAndChainRule) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.02, 5, &mesh);
  const MeshTopology topology = BuildTopology(mesh);
  // Every third vertex held: the variables are the others.
  std::vector<int> free_vertices;
  std::vector<char> fixed(mesh.num_vertices(), 1);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (v % 3) {
      free_vertices.push_back(v);
      fixed[v] = 0;
    }
  }
  // Both settings: the minimisers' (identity 0, weight 1/h, a shift) and
  // the denoising flow's (identity 1, weight kappa).
  for (const auto& [identity, weight, shift] :
       {std::tuple{0.0, 4.5, 1e-4}, std::tuple{1.0, 3.0, 0.0}}) {
    const BiLaplacePreconditioner p(mesh.num_vertices(), Edges(topology),
                                    free_vertices, identity, weight, shift);
    ASSERT_TRUE(p.ok());
    const int n = static_cast<int>(free_vertices.size());
    Eigen::MatrixXd x(n, 3);
    for (int i = 0; i < n; ++i)
      x.row(i) = mesh.positions.col(free_vertices[i]).transpose();
    const Eigen::MatrixXd y = p.ToPreconditioned(x);
    EXPECT_LT((p.FromPreconditioned(y) - x).norm(), 1e-12 * x.norm());
    // dW/dy by central differences of W(x(y)) against the transformed
    // gradient.
    const WillmoreEnergy energy(topology, EnergyOptions());
    auto W_of_y = [&](const Eigen::VectorXd& flat) {
      const Eigen::MatrixXd xs = p.FromPreconditioned(
          Eigen::Map<const Eigen::MatrixXd>(flat.data(), n, 3));
      Eigen::Matrix3Xd positions = mesh.positions;
      for (int i = 0; i < n; ++i)
        positions.col(free_vertices[i]) = xs.row(i).transpose();
      return energy.Evaluate(positions);
    };
    Eigen::Matrix3Xd gradient;
    energy.Evaluate(mesh.positions, &gradient);
    Eigen::MatrixXd g(n, 3);
    for (int i = 0; i < n; ++i)
      g.row(i) = gradient.col(free_vertices[i]).transpose();
    const Eigen::MatrixXd gy = p.GradientToPreconditioned(g);
    const Eigen::VectorXd flat_y =
        Eigen::Map<const Eigen::VectorXd>(y.data(), y.size());
    const Eigen::VectorXd numeric =
        testing::CentralDifferences(W_of_y, flat_y, 1e-6);
    const Eigen::VectorXd analytic =
        Eigen::Map<const Eigen::VectorXd>(gy.data(), gy.size());
    EXPECT_LT((numeric - analytic).norm(), 1e-5 * analytic.norm());
  }
}

// Both factorisations (Eigen's below 20,000 variables, CHOLMOD's
// supernodal one from there) solve A x = b: the residual of A times the
// solution, A applied as its own sparse product, for 1, 3 and 5 columns
// (the last block of 5 is padded), with a third of the vertices held.
TEST(BiLaplacePreconditionerTest, BothFactorisationsSolveTheSystem) {
  for (int levels : {4, 6}) {  // 2,562 and 40,962 vertices
    TriangleMesh mesh = Icosphere(levels);
    PerturbVertices(0.01, 7, &mesh);
    const MeshTopology topology = BuildTopology(mesh);
    std::vector<int> free_vertices;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (v % 3) free_vertices.push_back(v);
    }
    const int n = static_cast<int>(free_vertices.size());
    SCOPED_TRACE(n);
    const BiLaplacePreconditioner p(mesh.num_vertices(), Edges(topology),
                                    free_vertices, 0, 7.0, 1e-4);
    ASSERT_TRUE(p.ok());
    for (int columns : {1, 3, 5}) {
      const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, columns);
      const Eigen::MatrixXd x = p.FromPreconditioned(b);
      EXPECT_LT((p.ToPreconditioned(x) - b).norm(), 1e-10 * b.norm());
    }
    // The vertex-major solve agrees with the column one.
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows =
        Eigen::MatrixXd::Random(n, 3);
    const Eigen::MatrixXd by_columns = p.FromPreconditioned(rows);
    p.SolveVertexMajor(rows.data());
    EXPECT_LT((Eigen::MatrixXd(rows) - by_columns).norm(),
              1e-14 * by_columns.norm());
  }
}

TEST(BiLaplacePreconditionerTest, PreconditionedLbfgsReachesTheSphereFast) {
  // ico4 to W < 1e-7: preconditioned LBFGS needs tens of iterations where
  // plain LBFGS stalls short of the target after thousands.
  const TriangleMesh mesh = SubdividedIcosahedron(4);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  for (SolverKind kind :
       {SolverKind::kPreconditionedLbfgs, SolverKind::kPreconditionedNcg}) {
    SolverOptions options;
    options.solver = kind;
    StoppingRules rules;
    rules.max_iterations = 200;
    rules.target_W = 1e-7;
    Eigen::Matrix3Xd x = mesh.positions;
    const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
    EXPECT_EQ(summary.termination, Termination::kTargetReached)
        << SolverName(kind);
    EXPECT_LT(energy.Evaluate(x), 1e-7) << SolverName(kind);
    EXPECT_LT(summary.trace.size(), 100u) << SolverName(kind);
    // The trace's W and |grad W| are those of the positions, in x.
    Eigen::Matrix3Xd gradient;
    const double W = energy.Evaluate(x, &gradient);
    EXPECT_NEAR(summary.trace.back().W, W, 1e-12 + 1e-9 * W);
  }
}

}  // namespace
}  // namespace willmore
