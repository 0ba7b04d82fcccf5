#include "willmore/willmore_hessian.h"

#include <gtest/gtest.h>

#include <random>

#include "willmore/corner_angle.h"
#include "willmore/diamond_angle.h"
#include "willmore/linearized_operator.h"
#include "willmore/shapes.h"
#include "willmore/surface_constraints.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

// Central differences of `gradient` (a map from a vector of coordinates to
// its gradient), column by column: the Hessian the exact gradient implies.
Eigen::MatrixXd DifferencedJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& gradient,
    const Eigen::VectorXd& x, double h) {
  Eigen::MatrixXd jacobian(x.size(), x.size());
  for (int k = 0; k < x.size(); ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    jacobian.col(k) = (gradient(plus) - gradient(minus)) / (2 * h);
  }
  return jacobian;
}

Eigen::VectorXd DiamondGradientVector(const Eigen::VectorXd& x) {
  Eigen::Vector3d p[4];
  for (int m = 0; m < 4; ++m) p[m] = x.segment<3>(3 * m);
  const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
  double beta;
  Eigen::Vector3d g[4];
  Eigen::VectorXd out = Eigen::VectorXd::Zero(12);
  if (!DiamondAngleAndGradient(points, kDefaultSingularSinBeta, &beta, g))
    return out;
  for (int m = 0; m < 4; ++m) out.segment<3>(3 * m) = g[m];
  return out;
}

TEST(DiamondAngleHessianTest, MatchesCentralDifferencesOfTheGradient) {
  std::mt19937 random(7);
  std::normal_distribution<double> normal(0, 1);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd x(12);
    for (int k = 0; k < 12; ++k) x[k] = normal(random);
    Eigen::Vector3d p[4];
    for (int m = 0; m < 4; ++m) p[m] = x.segment<3>(3 * m);
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    const double sin_beta = std::sin(DiamondAngle(p[0], p[1], p[2], p[3]));
    // Away from the cone points, where a difference step of 1e-6 would
    // cross to the other branch.
    if (sin_beta < 0.05) continue;
    Eigen::Matrix<double, 12, 12> hessian;
    ASSERT_TRUE(DiamondAngleHessian(points, kDefaultSingularSinBeta, &hessian));
    const Eigen::MatrixXd differenced =
        DifferencedJacobian(DiamondGradientVector, x, 1e-6);
    // The differences are of the exact gradient, so any asymmetry of the
    // true Hessian would show here, whatever symmetrising the code does.
    EXPECT_LT((hessian - differenced).norm(), 1e-6 * differenced.norm())
        << "trial " << trial << ", sin beta " << sin_beta;
    EXPECT_LT((differenced - differenced.transpose()).norm(),
              1e-6 * differenced.norm());
    EXPECT_EQ((hessian - hessian.transpose()).norm(), 0);
    // Translation invariance: every block row sums to zero.
    for (int r = 0; r < 12; ++r) {
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int m = 0; m < 4; ++m) sum += hessian(r, 3 * m + c);
        EXPECT_LT(std::abs(sum), 1e-12 * hessian.norm());
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// The Hessian is that of beta itself, whose value is invariant under cyclic
// shifts and reflections of the cycle: permuting the points permutes the
// Hessian's blocks.
TEST(DiamondAngleHessianTest, FollowsTheCycleSymmetries) {
  std::mt19937 random(11);
  std::normal_distribution<double> normal(0, 1);
  Eigen::Vector3d p[4];
  for (Eigen::Vector3d& q : p)
    q = Eigen::Vector3d(normal(random), normal(random), normal(random));
  const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
  Eigen::Matrix<double, 12, 12> h;
  ASSERT_TRUE(DiamondAngleHessian(points, kDefaultSingularSinBeta, &h));
  const int orders[3][4] = {{1, 2, 3, 0}, {3, 2, 1, 0}, {2, 1, 0, 3}};
  for (const auto& order : orders) {
    const Eigen::Vector3d* permuted[4];
    for (int m = 0; m < 4; ++m) permuted[m] = &p[order[m]];
    Eigen::Matrix<double, 12, 12> g;
    ASSERT_TRUE(DiamondAngleHessian(permuted, kDefaultSingularSinBeta, &g));
    for (int s = 0; s < 4; ++s) {
      for (int t = 0; t < 4; ++t) {
        EXPECT_LT((g.block<3, 3>(3 * s, 3 * t) -
                   h.block<3, 3>(3 * order[s], 3 * order[t]))
                      .norm(),
                  1e-12 * h.norm());
      }
    }
  }
}

TEST(DiamondAngleHessianTest, SingularDiamondsGiveZero) {
  // Four points on a circle: beta = 0.
  const Eigen::Vector3d p[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
  Eigen::Matrix<double, 12, 12> h;
  h.setOnes();
  EXPECT_FALSE(DiamondAngleHessian(points, kDefaultSingularSinBeta, &h));
  EXPECT_EQ(h.norm(), 0);
}

TEST(CornerAngleTermHessianTest, MatchesCentralDifferencesOfTheGradient) {
  std::mt19937 random(5);
  std::normal_distribution<double> normal(0, 1);
  auto gradient = [](const Eigen::VectorXd& x) {
    CornerAngleDerivative d;
    const Eigen::Vector3d o = x.segment<3>(0), a = x.segment<3>(3),
                          b = x.segment<3>(6);
    CornerAngleTermAndDerivative(o, a, b, kDefaultSingularSinBeta, &d);
    const Eigen::Vector3d u = a - o, w = b - o;
    Eigen::VectorXd out(9);
    out.segment<3>(3) = d.arm_a_u * u + d.arm_a_w * w;
    out.segment<3>(6) = d.arm_b_u * u + d.arm_b_w * w;
    out.segment<3>(0) = -(out.segment<3>(3) + out.segment<3>(6));
    return out;
  };
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd x(9);
    for (int k = 0; k < 9; ++k) x[k] = normal(random);
    Eigen::Matrix<double, 9, 9> h;
    ASSERT_TRUE(CornerAngleTermHessian(x.segment<3>(0), x.segment<3>(3),
                                       x.segment<3>(6), kDefaultSingularSinBeta,
                                       &h));
    const Eigen::MatrixXd differenced = DifferencedJacobian(gradient, x, 1e-6);
    EXPECT_LT((h - differenced).norm(), 1e-6 * differenced.norm());
  }
}

// The area and enclosed-volume Hessians, added to W's (AddMeasureHessians)
// on a closed mesh, against central differences of the measures' exact
// gradients (surface_constraints.h; the volume is taken about the centroid
// there, which a closed mesh's volume does not depend on).
TEST(MeasureHessianTest, AreaAndVolumeMatchCentralDifferences) {
  TriangleMesh mesh = Icosphere(1);
  PerturbVertices(0.05, 2, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const int n = mesh.num_vertices();
  Eigen::VectorXd x(3 * n);
  for (int v = 0; v < n; ++v) x.segment<3>(3 * v) = mesh.positions.col(v);
  for (int measure = 0; measure < 2; ++measure) {
    WillmoreHessian w_only(energy), with_measure(energy);
    w_only.Evaluate(mesh.positions);
    with_measure.Evaluate(mesh.positions);
    with_measure.AddMeasureHessians(mesh.positions, mesh.triangles,
                                    measure == 0 ? 1 : 0, measure == 1 ? 1 : 0);
    const Eigen::MatrixXd H =
        Eigen::MatrixXd(with_measure.ToSparse() - w_only.ToSparse());
    auto gradient = [&](const Eigen::VectorXd& z) {
      const Eigen::Matrix3Xd p =
          Eigen::Map<const Eigen::Matrix3Xd>(z.data(), 3, n);
      Eigen::Matrix3Xd g;
      if (measure == 0) {
        AreaAndGradient(p, mesh.triangles, &g);
      } else {
        VolumeAndGradient(p, mesh.triangles, &g);
      }
      return Eigen::VectorXd(
          Eigen::Map<const Eigen::VectorXd>(g.data(), 3 * n));
    };
    const Eigen::MatrixXd differenced = DifferencedJacobian(gradient, x, 1e-6);
    EXPECT_LT((H - differenced).norm(), 1e-6 * differenced.norm())
        << (measure == 0 ? "area" : "volume");
    EXPECT_LT((H - H.transpose()).norm(), 1e-13 * H.norm());
  }
}

// The assembled Hessian of W against central differences of W's exact
// gradient over the variables, with every other vertex held.
void ExpectHessianMatchesDifferences(const TriangleMesh& mesh,
                                     const EnergyOptions& options,
                                     const std::vector<char>& held) {
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  std::vector<int> variable_of_vertex(mesh.num_vertices(), -1);
  std::vector<int> vertex_of_variable;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (held[v]) continue;
    variable_of_vertex[v] = static_cast<int>(vertex_of_variable.size());
    vertex_of_variable.push_back(v);
  }
  WillmoreHessian hessian(energy, variable_of_vertex);
  hessian.Evaluate(mesh.positions);
  const int n = static_cast<int>(vertex_of_variable.size());
  ASSERT_EQ(hessian.size(), 3 * n);
  auto gradient = [&](const Eigen::VectorXd& z) {
    Eigen::Matrix3Xd x = mesh.positions;
    for (int i = 0; i < n; ++i)
      x.col(vertex_of_variable[i]) = z.segment<3>(3 * i);
    Eigen::Matrix3Xd g;
    energy.Evaluate(x, &g);
    Eigen::VectorXd out(3 * n);
    for (int i = 0; i < n; ++i)
      out.segment<3>(3 * i) = g.col(vertex_of_variable[i]);
    return out;
  };
  Eigen::VectorXd z(3 * n);
  for (int i = 0; i < n; ++i)
    z.segment<3>(3 * i) = mesh.positions.col(vertex_of_variable[i]);
  const Eigen::MatrixXd differenced = DifferencedJacobian(gradient, z, 1e-6);
  const Eigen::MatrixXd H = Eigen::MatrixXd(hessian.ToSparse());
  EXPECT_LT((H - differenced).norm(), 1e-6 * differenced.norm())
      << BoundaryModeName(energy.boundary());
  EXPECT_EQ((H - H.transpose()).norm(), 0);
  // Multiply agrees with the assembled matrix.
  Eigen::VectorXd y;
  hessian.Multiply(z, &y);
  EXPECT_LT((y - H * z).norm(), 1e-13 * (H * z).norm() + 1e-300);
}

TEST(WillmoreHessianTest, ClosedMesh) {
  TriangleMesh mesh = Icosphere(1);
  PerturbVertices(0.05, 3, &mesh);
  ExpectHessianMatchesDifferences(mesh, EnergyOptions(),
                                  std::vector<char>(mesh.num_vertices(), 0));
}

TEST(WillmoreHessianTest, EveryBoundaryModeAndHeldVertices) {
  TriangleMesh disk = SubdivideMidpoint(RegularPolygonFan(7));
  PerturbVertices(0.05, 8, &disk);
  const MeshTopology topology = BuildTopology(disk);
  for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
    EnergyOptions options;
    options.boundary = mode;
    ExpectHessianMatchesDifferences(disk, options,
                                    std::vector<char>(disk.num_vertices(), 0));
    // The boundary held, as restoration and G1 filling hold it.
    std::vector<char> held(disk.num_vertices(), 0);
    for (int v = 0; v < disk.num_vertices(); ++v)
      held[v] = topology.is_boundary_vertex(v);
    ExpectHessianMatchesDifferences(disk, options, held);
  }
  // A mixed boundary: an annulus with one loop free and one fixed.
  TriangleMesh annulus = OpenCylinder(8, 4);
  PerturbVertices(0.03, 2, &annulus);
  EnergyOptions mixed;
  mixed.free_loops = {true, false};
  ExpectHessianMatchesDifferences(annulus, mixed,
                                  std::vector<char>(annulus.num_vertices(), 0));
}

TEST(WillmoreHessianTest, ThreadsGiveTheSameMatrix) {
  TriangleMesh mesh = Icosphere(4);  // 7680 diamonds: two threads' worth
  PerturbVertices(0.02, 4, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  WillmoreHessian one(energy), two(energy), again(energy);
  one.Evaluate(mesh.positions, 1);
  two.Evaluate(mesh.positions, 2);
  again.Evaluate(mesh.positions, 2);
  const Eigen::SparseMatrix<double> a = one.ToSparse(), b = two.ToSparse(),
                                    c = again.ToSparse();
  EXPECT_EQ((b - c).norm(), 0);
  EXPECT_LT((a - b).norm(), 1e-13 * a.norm());
}

// W is Moebius-invariant, so its gradient field is equivariant and, at a
// critical point, H annihilates the ten generators.  The round icosphere
// (every vertex on the unit sphere, W = 0) is one.
TEST(WillmoreHessianTest, MoebiusGeneratorsAreInTheNullSpaceAtARoundSphere) {
  const TriangleMesh sphere = Icosphere(2);
  const WillmoreEnergy energy(BuildTopology(sphere), EnergyOptions());
  ASSERT_LT(energy.Evaluate(sphere.positions), 1e-12);
  WillmoreHessian hessian(energy);
  hessian.Evaluate(sphere.positions);
  const Eigen::MatrixXd fields =
      MoebiusFields(sphere.positions, Eigen::Vector3d(0.1, -0.2, 0.3));
  const Eigen::SparseMatrix<double> H = hessian.ToSparse();
  // The yardstick: H on a generic field of the same size.
  std::mt19937 random(3);
  std::normal_distribution<double> normal(0, 1);
  Eigen::VectorXd generic(fields.rows());
  for (int k = 0; k < generic.size(); ++k) generic[k] = normal(random);
  const double scale = (H * generic).norm() / generic.norm();
  ASSERT_GT(scale, 1);
  for (int f = 0; f < 10; ++f) {
    const Eigen::VectorXd field = fields.col(f);
    EXPECT_LT((H * field).norm(), 1e-10 * scale * field.norm())
        << "field " << f;
  }
}

// Away from a critical point the similarities act on grad W in closed
// form, which H must reproduce: grad W is translation-invariant (H t = 0),
// rotation-equivariant (H (w x p) = w x grad W, vertex by vertex) and
// homogeneous of degree -1 (Euler: H p = -grad W).
TEST(WillmoreHessianTest, SimilarityIdentitiesAwayFromACriticalPoint) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.08, 12, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  WillmoreHessian hessian(energy);
  hessian.Evaluate(mesh.positions);
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(mesh.positions, &gradient);
  const int n = mesh.num_vertices();
  const Eigen::MatrixXd fields =
      MoebiusFields(mesh.positions, Eigen::Vector3d::Zero());
  const double g_norm = gradient.norm();
  Eigen::VectorXd h_field;
  for (int c = 0; c < 3; ++c) {
    hessian.Multiply(fields.col(c), &h_field);
    EXPECT_LT(h_field.norm(), 1e-10 * g_norm) << "translation " << c;
    hessian.Multiply(fields.col(3 + c), &h_field);
    double error = 0;
    for (int v = 0; v < n; ++v) {
      error +=
          (h_field.segment<3>(3 * v) -
           Eigen::Vector3d::Unit(c).cross(Eigen::Vector3d(gradient.col(v))))
              .squaredNorm();
    }
    EXPECT_LT(std::sqrt(error), 1e-10 * g_norm) << "rotation " << c;
  }
  hessian.Multiply(fields.col(6), &h_field);
  const Eigen::Map<const Eigen::VectorXd> g(gradient.data(), gradient.size());
  EXPECT_LT((h_field + g).norm(), 1e-10 * g_norm);
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// The Hessian of the kink-smoothed energy (diamond_angle.h) near and at
// cone points, where the Hessian of beta itself does not exist.
TEST(WillmoreHessianTest, KinkSmoothedEnergyNearAndAtConePoints) {
  EnergyOptions options;
  options.kink_radius = 0.2;
  for (double noise : {0.0, 0.02}) {
    TriangleMesh mesh = TorusOfRevolution(3, 1, 6, 8);
    if (noise > 0) PerturbVertices(noise, 5, &mesh);
    ExpectHessianMatchesDifferences(mesh, options,
                                    std::vector<char>(mesh.num_vertices(), 0));
  }
}

}  // namespace
}  // namespace willmore
