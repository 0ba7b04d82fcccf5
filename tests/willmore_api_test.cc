// The matrix entry point (willmore/willmore.h): the closed form, the
// gradient against central differences, and refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"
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

}  // namespace
}  // namespace willmore
