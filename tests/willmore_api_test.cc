// The matrix entry point (willmore/willmore.h): the closed form, the
// gradient against central differences, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "test_util.h"
#include "willmore/mesh_measures.h"
#include "willmore/shapes.h"
#include "willmore/willmore.h"

namespace willmore {
namespace {

TEST(WillmoreApiTest, EnergyOfMatricesMatchesTheClosedForm) {
  const TriangleMesh mesh = SubdividedIcosahedron(2);
  const Eigen::MatrixXd V = mesh.positions.transpose();
  const Eigen::MatrixXi F = mesh.triangles.transpose();
  EXPECT_NEAR(Energy(V, F), 12 * M_PI, 1e-12 * 12 * M_PI);
}

TEST(WillmoreApiTest, GradientMatchesCentralDifferences) {
  TriangleMesh mesh = Icosphere(1);
  PerturbVertices(0.02, 9, &mesh);
  const Eigen::MatrixXd V = mesh.positions.transpose();
  const Eigen::MatrixXi F = mesh.triangles.transpose();
  Eigen::MatrixXd G;
  Energy(V, F, &G);
  ASSERT_EQ(G.rows(), V.rows());
  ASSERT_EQ(G.cols(), 3);
  const Eigen::VectorXd x =
      Eigen::Map<const Eigen::VectorXd>(V.data(), V.size());
  const Eigen::VectorXd numeric = testing::CentralDifferences(
      [&](const Eigen::VectorXd& y) {
        return Energy(Eigen::Map<const Eigen::MatrixXd>(y.data(), V.rows(), 3),
                      F);
      },
      x, 1e-6);
  const Eigen::VectorXd analytic =
      Eigen::Map<const Eigen::VectorXd>(G.data(), G.size());
  EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm());
}

// V with two columns, an index out of range, and the first 10 faces of an
// icosahedron, which leave vertex 3 in no triangle: before the check, that
// last one sent BuildTopology round an empty ring until memory ran out.
TEST(WillmoreApiTest, BadMatricesAreRefusedInOneLine) {
  const TriangleMesh mesh = Icosahedron();
  const Eigen::MatrixXd V = mesh.positions.transpose();
  const Eigen::MatrixXi F = mesh.triangles.transpose();
  for (const auto& [v, f] :
       {std::pair<Eigen::MatrixXd, Eigen::MatrixXi>{V.leftCols(2), F},
        std::pair<Eigen::MatrixXd, Eigen::MatrixXi>{
            V, Eigen::MatrixXi::Constant(1, 3, 99)},
        std::pair<Eigen::MatrixXd, Eigen::MatrixXi>{V, F.topRows(10)}}) {
    try {
      Energy(v, f);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("(V, F)", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST(WillmoreApiTest, MinimizeOfMatricesReachesTheRoundSphere) {
  TriangleMesh mesh = Icosphere(3);
  PerturbVertices(0.02, 5, &mesh);
  const Eigen::MatrixXd V = mesh.positions.transpose();
  const Eigen::MatrixXi F = mesh.triangles.transpose();
  const Result result = Minimize(V, F);
  ASSERT_EQ(result.V.rows(), V.rows());
  EXPECT_LT(Energy(result.V, F), 1e-7);
  EXPECT_GT(Energy(V, F), 1);
  EXPECT_NEAR(result.summary.final_W, Energy(result.V, F), 1e-12);
  // Round (W is Moebius invariant, so a round sphere, not necessarily
  // centred on the vertices' centroid): the least-squares sphere |x|^2 =
  // 2 c.x + d through the vertices fits every one of them.
  Eigen::MatrixXd A(V.rows(), 4);
  A << 2 * result.V, Eigen::VectorXd::Ones(V.rows());
  const Eigen::VectorXd b = result.V.rowwise().squaredNorm();
  const Eigen::Vector4d fit = A.colPivHouseholderQr().solve(b);
  const Eigen::RowVector3d centre = fit.head<3>().transpose();
  const double radius = std::sqrt(fit[3] + centre.squaredNorm());
  const Eigen::VectorXd radii = (result.V.rowwise() - centre).rowwise().norm();
  EXPECT_LT((radii.array() - radius).abs().maxCoeff(), 1e-4 * radius);
}

TEST(WillmoreApiTest, FillOfMatricesPutsTheCapBackOnTheSphere) {
  // A unit icosphere without its cap z > 0.6.
  const TriangleMesh sphere = Icosphere(3);
  std::vector<int> kept;
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    bool cap = true;
    for (int s = 0; s < 3; ++s)
      cap = cap && sphere.positions(2, sphere.triangles(s, t)) > 0.6;
    if (!cap) kept.push_back(t);
  }
  Eigen::MatrixXi F(kept.size(), 3);
  for (size_t r = 0; r < kept.size(); ++r)
    F.row(r) = sphere.triangles.col(kept[r]).transpose();
  // Drop the vertices no kept triangle uses.
  std::vector<int> index(sphere.num_vertices(), -1);
  std::vector<int> used;
  for (int r = 0; r < F.rows(); ++r) {
    for (int c = 0; c < 3; ++c) {
      int& i = index[F(r, c)];
      if (i < 0) {
        i = static_cast<int>(used.size());
        used.push_back(F(r, c));
      }
      F(r, c) = i;
    }
  }
  Eigen::MatrixXd V(used.size(), 3);
  for (size_t v = 0; v < used.size(); ++v)
    V.row(v) = sphere.positions.col(used[v]).transpose();
  const FillMatrixResult filled = Fill(V, F);
  ASSERT_EQ(filled.patches.size(), 1u);
  EXPECT_EQ(filled.border_loop, -1);
  ASSERT_GT(filled.V.rows(), V.rows());
  EXPECT_EQ(filled.V.topRows(V.rows()), V);
  EXPECT_EQ(filled.F.topRows(F.rows()), F);
  for (Eigen::Index v = V.rows(); v < filled.V.rows(); ++v)
    EXPECT_NEAR(filled.V.row(v).norm(), 1, 1e-2) << v;
  EXPECT_EQ(filled.fairing.termination, Termination::kConvergence);
}

// A mesh that cannot be oriented relaxes as the others do (each vertex
// star's normal oriented on its own), and so backward Euler's steps end at
// the angle floor once the relaxation has begun: without the relaxation the
// figure-8 Klein bottle ended at the collapse guard after 5 steps, at a
// fiftieth of the input's smallest angle.
TEST(WillmoreApiTest, FlowOfAKleinBottleKeepsItsTriangles) {
  const TriangleMesh klein = KleinBottle(3, 48, 24);
  const Eigen::MatrixXd V = klein.positions.transpose();
  const Eigen::MatrixXi F = klein.triangles.transpose();
  FlowCallOptions options;
  options.flow.integrator = Integrator::kBackwardEuler;
  options.flow.solver.solver = SolverKind::kLevenbergMarquardt;
  options.rules.max_iterations = 6;
  const Result result = Flow(V, F, options);
  const Eigen::Matrix3Xd x = result.V.transpose();
  const double input_angle =
      SmallestTriangleAngle(klein.positions, klein.triangles);
  EXPECT_NE(result.summary.termination, Termination::kEdgeCollapse)
      << result.summary.message;
  EXPECT_GE(SmallestTriangleAngle(x, klein.triangles), 0.5 * input_angle);
  EXPECT_LT(result.summary.final_W, 0.6 * result.summary.initial_W);
}

TEST(WillmoreApiTest, OptionsThatCannotBeUsedThrowOptionsErrorNotAbort) {
  const TriangleMesh mesh = Icosphere(2);
  const Eigen::MatrixXd V = mesh.positions.transpose();
  const Eigen::MatrixXi F = mesh.triangles.transpose();
  auto refused = [](const std::function<void()>& call,
                    const std::string& expected) {
    try {
      call();
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const OptionsError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(expected), std::string::npos) << message;
      EXPECT_EQ(message.find("--"), std::string::npos) << message;
    }
  };
  MinimizeOptions gradient_lbfgs;
  gradient_lbfgs.automatic_solver = false;
  gradient_lbfgs.solver.solver = SolverKind::kLbfgs;
  gradient_lbfgs.solver.residual = ResidualForm::kGradient;
  refused([&] { Minimize(V, F, gradient_lbfgs); },
          "the gradient residual takes lm or dogleg");
  FlowCallOptions backward_semi_implicit;
  backward_semi_implicit.flow.integrator = Integrator::kBackwardEuler;
  backward_semi_implicit.flow.solver.solver = SolverKind::kSemiImplicit;
  backward_semi_implicit.rules.max_iterations = 1;
  refused([&] { Flow(V, F, backward_semi_implicit); },
          "backward Euler needs a trust-region or line-search solver");
  refused([&] { Restore(V, F, VertexMask(3, 1)); }, "entries for");
  refused([&] { Restore(V, F, VertexMask(V.rows(), 0)); },
          "no vertex is free to move");
  refused([&] { Restore(V, F, {}); }, "needs a selection");
  DenoiseOptions no_steps;
  no_steps.max_steps = 0;
  refused([&] { Denoise(V, F, no_steps); }, "denoising steps");
  MinimizeOptions no_iterations;
  no_iterations.rules.max_iterations = 0;
  refused([&] { Minimize(V, F, no_iterations); }, "iteration limit");
  // A closed mesh has nothing to fill: an input problem.
  EXPECT_THROW(Fill(V, F), InputError);
  // One family: every refusal is a willmore::Error.
  EXPECT_THROW(Restore(V, F, {}), Error);
}

}  // namespace
}  // namespace willmore
