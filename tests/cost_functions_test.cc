// The Ceres building blocks: analytic Jacobians against central
// differences, the loss against its closed form, and the Problem's cost
// against the energy.
#include <ceres/cost_function.h>
#include <ceres/crs_matrix.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "chord_loss.h"
#include "corner_costs.h"
#include "diamond_costs.h"
#include "gradient_equations.h"
#include "proximal_cost.h"
#include "test_util.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"
#include "willmore/willmore_problem.h"

namespace willmore {
namespace {

// Compares a cost function's Jacobian with central differences of its
// residuals (step h, chosen here: Ceres' GradientChecker's default Ridders
// step of 0.32 would invert the triangles), normwise.
void ExpectJacobianMatchesNumeric(const ceres::CostFunction& cost,
                                  std::vector<std::vector<double>> blocks) {
  const int num_residuals = cost.num_residuals();
  const int num_blocks = static_cast<int>(blocks.size());
  std::vector<double*> parameters;
  for (auto& b : blocks) parameters.push_back(b.data());
  std::vector<std::vector<double>> jacobians(num_blocks);
  std::vector<double*> jacobian_pointers;
  for (int b = 0; b < num_blocks; ++b) {
    jacobians[b].resize(num_residuals * blocks[b].size());
    jacobian_pointers.push_back(jacobians[b].data());
  }
  std::vector<double> residuals(num_residuals), plus(num_residuals),
      minus(num_residuals);
  ASSERT_TRUE(cost.Evaluate(parameters.data(), residuals.data(),
                            jacobian_pointers.data()));
  // Ceres asks for some blocks only (held vertices): each block alone, the
  // others null, gives the same residuals and that block's same Jacobian.
  for (int b = 0; b < num_blocks; ++b) {
    std::vector<double> alone(jacobians[b].size(), NAN), r(num_residuals);
    std::vector<double*> only(num_blocks, nullptr);
    only[b] = alone.data();
    ASSERT_TRUE(cost.Evaluate(parameters.data(), r.data(), only.data()));
    EXPECT_EQ(r, residuals) << "block " << b;
    EXPECT_EQ(alone, jacobians[b]) << "block " << b;
  }
  const double h = 1e-6;
  double error = 0, norm = 0;
  // Column by column (one parameter each), kept to compare each against the
  // whole Jacobian's scale: a wrong small column hides in the total norm.
  std::vector<std::pair<double, double>> columns;  // error^2, norm^2
  for (int b = 0; b < num_blocks; ++b) {
    const int size = static_cast<int>(blocks[b].size());
    for (int c = 0; c < size; ++c) {
      const double saved = blocks[b][c];
      blocks[b][c] = saved + h;
      cost.Evaluate(parameters.data(), plus.data(), nullptr);
      blocks[b][c] = saved - h;
      cost.Evaluate(parameters.data(), minus.data(), nullptr);
      blocks[b][c] = saved;
      double column_error = 0, column_norm = 0;
      for (int r = 0; r < num_residuals; ++r) {
        const double numeric = (plus[r] - minus[r]) / (2 * h);
        const double analytic = jacobians[b][r * size + c];
        column_error += (numeric - analytic) * (numeric - analytic);
        column_norm += numeric * numeric;
      }
      columns.emplace_back(column_error, column_norm);
      error += column_error;
      norm += column_norm;
    }
  }
  EXPECT_LT(std::sqrt(error), 1e-6 * std::sqrt(norm));
  for (size_t k = 0; k < columns.size(); ++k) {
    EXPECT_LT(std::sqrt(columns[k].first),
              1e-6 * std::sqrt(columns[k].second) + 1e-8 * std::sqrt(norm))
        << "column " << k;
  }
}

std::vector<std::vector<double>> RandomBlocks(int count, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::vector<double>> blocks(count, std::vector<double>(3));
  for (auto& b : blocks) {
    for (double& x : b) x = u(*rng);
  }
  return blocks;
}

TEST(CostFunctionsTest, DiamondJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(12);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto blocks = RandomBlocks(4, &rng);
    Eigen::Vector3d p[4];
    for (int m = 0; m < 4; ++m) p[m] = Eigen::Vector3d(blocks[m].data());
    if (std::sin(DiamondAngle(p[0], p[1], p[2], p[3])) < 0.05) continue;
    ++checked;
    ExpectJacobianMatchesNumeric(DiamondChordCost(), blocks);
    ExpectJacobianMatchesNumeric(DiamondScalarCost(), blocks);
  }
  EXPECT_GE(checked, 24);  // most of the 30
}

TEST(CostFunctionsTest, CornerJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 30; ++trial) {
    const auto blocks = RandomBlocks(3, &rng);
    ExpectJacobianMatchesNumeric(CornerChordCost(), blocks);
    ExpectJacobianMatchesNumeric(CornerScalarCost(), blocks);
  }
}

TEST(CostFunctionsTest, ProximalCost) {
  const double target[3] = {1, 2, 3};
  double dt = 0.25;
  const ProximalCost cost(target, &dt);
  std::vector<double> x = {2, 2, 5};
  const double* parameters[] = {x.data()};
  double r[3];
  cost.Evaluate(parameters, r, nullptr);
  EXPECT_NEAR(0.5 * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]),
              (1 + 0 + 4) / (2 * dt), 1e-15);
  dt = 1;  // read through the pointer
  cost.Evaluate(parameters, r, nullptr);
  EXPECT_NEAR(r[2], 2, 1e-15);
  ExpectJacobianMatchesNumeric(cost, {x});
}

TEST(ChordLossTest, HalfRhoOfTheChordIsTheAngle) {
  const ChordLoss loss;
  for (double angle : {1e-7, 1e-4, 0.3, 1.0, 2.0, 3.0, M_PI - 1e-3}) {
    const double chord = 2 * std::sin(angle / 2);
    double rho[3];
    loss.Evaluate(chord * chord, rho);
    EXPECT_NEAR(rho[0] / 2, angle, 1e-15 + 1e-12 * angle) << angle;
    // rho' against a central difference.
    const double s = chord * chord, h = 1e-4 * std::min(s, 4 - s);
    double plus[3], minus[3];
    loss.Evaluate(s + h, plus);
    loss.Evaluate(s - h, minus);
    EXPECT_NEAR(rho[1], (plus[0] - minus[0]) / (2 * h), 1e-5 * rho[1]) << angle;
  }
  // Finite at the ends; exactly zero at s = 0.
  double rho[3];
  loss.Evaluate(0, rho);
  EXPECT_EQ(rho[0], 0);
  EXPECT_TRUE(std::isfinite(rho[1]) && std::isfinite(rho[2]));
  loss.Evaluate(4, rho);
  EXPECT_NEAR(rho[0] / 2, M_PI, 1e-8);
  EXPECT_TRUE(std::isfinite(rho[1]) && std::isfinite(rho[2]));
}

// Ceres' cost plus the constant is W, for every form and boundary.
TEST(WillmoreProblemTest, CostPlusConstantIsTheEnergy) {
  TriangleMesh sphere = Icosphere(2);
  PerturbVertices(0.05, 3, &sphere);
  TriangleMesh disk =
      SubdivideMidpoint(SubdivideMidpoint(RegularPolygonFan(7)));
  PerturbVertices(0.05, 4, &disk);
  const TriangleMesh* meshes[] = {&sphere, &disk};
  for (const TriangleMesh* mesh : meshes) {
    for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
      for (ResidualForm form : {ResidualForm::kChord, ResidualForm::kScalar}) {
        EnergyOptions options;
        options.boundary = mode;
        const MeshTopology topology = BuildTopology(*mesh);
        const WillmoreEnergy energy(topology, options);
        Eigen::Matrix3Xd x = mesh->positions;
        const std::vector<char> fixed = FixedVerticesFor(topology, options, 1);
        WillmoreProblem problem(energy, fixed, form, &x);
        double cost = 0;
        problem.problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost,
                                   nullptr, nullptr, nullptr);
        const double W = energy.Evaluate(x);
        EXPECT_NEAR(cost + problem.constant(), W, 1e-10 * std::abs(W))
            << ResidualFormName(form) << " " << BoundaryModeName(mode);
      }
    }
  }
}

// The gradient equations' residuals are grad W (checked against central
// differences of W) on the free vertices, and their Jacobian applied to the
// positions gives the residuals back (K X = grad W, the identity behind
// Equation (1): each gradient is a combination of edge vectors), for both
// boundaries and with a held ring.
TEST(GradientEquationsTest, ResidualsAreTheGradientAndJacobianIsK) {
  TriangleMesh sphere = Icosphere(1);
  PerturbVertices(0.05, 3, &sphere);
  TriangleMesh disk = SubdivideMidpoint(RegularPolygonFan(7));
  PerturbVertices(0.05, 4, &disk);
  const TriangleMesh* meshes[] = {&sphere, &disk};
  for (const TriangleMesh* mesh : meshes) {
    for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
      EnergyOptions options;
      options.boundary = mode;
      const MeshTopology topology = BuildTopology(*mesh);
      const WillmoreEnergy energy(topology, options);
      Eigen::Matrix3Xd x = mesh->positions;
      const std::vector<char> fixed = FixedVerticesFor(topology, options, 1);
      GradientEquationProblem problem(energy, fixed, &x);
      int num_free = 0;
      for (char f : fixed) num_free += !f;
      ASSERT_EQ(problem.num_free_vertices(), num_free);

      double cost = 0;
      std::vector<double> residuals;
      ceres::CRSMatrix jacobian;
      ceres::Problem::EvaluateOptions evaluate;
      problem.problem().GetParameterBlocks(&evaluate.parameter_blocks);
      problem.problem().Evaluate(evaluate, &cost, &residuals, nullptr,
                                 &jacobian);
      ASSERT_EQ(static_cast<int>(residuals.size()), 3 * num_free);
      // Residual blocks in order: vertex by vertex, x, y, z.
      const double h = 1e-6;
      double max_gradient = 0, max_error = 0;
      int row = 0;
      for (int v = 0; v < x.cols(); ++v) {
        if (fixed[v]) continue;
        for (int c = 0; c < 3; ++c, ++row) {
          Eigen::Matrix3Xd plus = x, minus = x;
          plus(c, v) += h;
          minus(c, v) -= h;
          const double numeric =
              (energy.Evaluate(plus) - energy.Evaluate(minus)) / (2 * h);
          max_gradient = std::max(max_gradient, std::abs(numeric));
          max_error = std::max(max_error, std::abs(residuals[row] - numeric));
        }
      }
      EXPECT_LT(max_error, 1e-6 * max_gradient) << BoundaryModeName(mode);
      // With nothing held the Jacobian is all of K, and J X = K X = grad W.
      // (With held vertices their columns of K are absent from J.)
      if (num_free == x.cols()) {
        std::vector<double> values(evaluate.parameter_blocks.size());
        for (size_t b = 0; b < values.size(); ++b)
          values[b] = *evaluate.parameter_blocks[b];
        for (int r = 0; r < jacobian.num_rows; ++r) {
          double sum = 0;
          for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k)
            sum += jacobian.values[k] * values[jacobian.cols[k]];
          EXPECT_NEAR(sum, residuals[r], 1e-9 * max_gradient) << "row " << r;
        }
      }
      EXPECT_NEAR(
          cost,
          0.5 * Eigen::Map<Eigen::VectorXd>(residuals.data(), residuals.size())
                    .squaredNorm(),
          1e-12 * (1 + cost));
    }
  }
}

// A trial point where W rose fails to evaluate (Ceres then shrinks its
// trust region): the safeguard that keeps the gradient equations a
// minimisation of W.
TEST(GradientEquationsTest, PointsWhereWRoseFailToEvaluate) {
  TriangleMesh sphere = Icosphere(1);
  PerturbVertices(0.05, 3, &sphere);
  const WillmoreEnergy energy(BuildTopology(sphere), EnergyOptions());
  Eigen::Matrix3Xd x = sphere.positions;
  GradientEquationState state(energy, &x);
  state.PrepareForEvaluation(/*evaluate_jacobians=*/true,
                             /*new_evaluation_point=*/true);
  EXPECT_TRUE(state.acceptable());
  const double W0 = state.W();
  Eigen::Matrix3Xd gradient = state.gradient();
  x += 1e-4 * gradient;  // uphill
  state.PrepareForEvaluation(false, true);
  EXPECT_GT(state.W(), W0);
  EXPECT_FALSE(state.acceptable());
  x -= 2e-4 * gradient;  // downhill from the accepted point
  state.PrepareForEvaluation(false, true);
  EXPECT_LT(state.W(), W0);
  EXPECT_TRUE(state.acceptable());
}

// Dogleg on the gradient equations: ico3 to W < 1e-7 in a handful of
// iterations (the chord residual's LM needs hundreds: see solver_test), W
// never rising over an accepted step; with a held ring the held vertices do
// not move.
TEST(GradientEquationsTest, DoglegConvergesLikeNewton) {
  const TriangleMesh ico = SubdividedIcosahedron(3);
  const WillmoreEnergy energy(BuildTopology(ico), EnergyOptions());
  for (SolverKind kind :
       {SolverKind::kDogleg, SolverKind::kLevenbergMarquardt}) {
    SolverOptions options;
    options.solver = kind;
    options.residual = ResidualForm::kGradient;
    options.num_threads = 1;
    StoppingRules rules;
    rules.max_iterations = 40;
    rules.target_W = 1e-7;
    Eigen::Matrix3Xd x = ico.positions;
    const SolveSummary summary =
        Minimize(energy, std::vector<char>(x.cols(), 0), options, rules, &x);
    EXPECT_EQ(summary.termination, Termination::kTargetReached)
        << SolverName(kind);
    EXPECT_LE(summary.trace.size(), 25u) << SolverName(kind);
    double previous = summary.initial_W;
    for (const IterationRecord& r : summary.trace) {
      if (!r.accepted) continue;
      EXPECT_LE(r.W, previous) << SolverName(kind) << " " << r.iteration;
      previous = r.W;
    }
  }
  // A disk with its boundary and the next ring held.
  TriangleMesh disk =
      SubdivideMidpoint(SubdivideMidpoint(RegularPolygonFan(7)));
  PerturbVertices(0.05, 4, &disk);
  const MeshTopology topology = BuildTopology(disk);
  const WillmoreEnergy disk_energy(topology, EnergyOptions());
  const std::vector<char> fixed =
      FixedVerticesFor(topology, EnergyOptions(), 1);
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  options.residual = ResidualForm::kGradient;
  StoppingRules rules;
  rules.max_iterations = 30;
  Eigen::Matrix3Xd x = disk.positions;
  const SolveSummary summary = Minimize(disk_energy, fixed, options, rules, &x);
  EXPECT_LT(summary.final_W, summary.initial_W);
  for (int v = 0; v < x.cols(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(x.col(v), disk.positions.col(v)) << v;
    }
  }
}

// From a noisy start the gradient equations can come to rest at a minimum
// of |grad W| that is no critical point of W; that is never reported as
// CONVERGENCE.
TEST(GradientEquationsTest, RestWithANonzeroGradientIsNoConvergence) {
  TriangleMesh noisy = Icosphere(3);
  PerturbVertices(0.03, 5, &noisy);
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  options.residual = ResidualForm::kGradient;
  options.num_threads = 1;
  StoppingRules rules;
  rules.max_iterations = 60;
  Eigen::Matrix3Xd x = noisy.positions;
  const SolveSummary summary =
      Minimize(energy, std::vector<char>(x.cols(), 0), options, rules, &x);
  // Measured: it comes to rest at W = 27.9 with |grad W| still 0.62 of
  // its start, and says so.
  EXPECT_EQ(summary.termination, Termination::kStalled) << summary.message;
  EXPECT_GT(summary.trace.back().gradient_norm,
            1e-6 * summary.trace.front().gradient_norm);
  EXPECT_GT(summary.final_W, 1);

  SolveSummary resting;
  resting.termination = Termination::kConvergence;
  resting.final_W = 27.9;
  resting.trace.resize(2);
  resting.trace[0].W = 100;
  resting.trace[0].gradient_norm = 50;
  resting.trace[1].W = 27.9;
  resting.trace[1].gradient_norm = 20;
  MarkFalseConvergenceOfTheGradientEquations(&resting);
  EXPECT_EQ(resting.termination, Termination::kStalled);
  resting.termination = Termination::kConvergence;
  resting.trace[1].gradient_norm = 1e-9;
  MarkFalseConvergenceOfTheGradientEquations(&resting);
  EXPECT_EQ(resting.termination, Termination::kConvergence);
}

TEST(VertexConstraintsTest, RingsAroundFixedLoops) {
  const TriangleMesh disk =
      SubdivideMidpoint(SubdivideMidpoint(RegularPolygonFan(6)));
  const MeshTopology topology = BuildTopology(disk);
  const std::vector<char> loop_only = FixedBoundaryVertices(topology, 0);
  const std::vector<char> one_ring = FixedBoundaryVertices(topology, 1);
  int boundary = 0, fixed0 = 0, fixed1 = 0;
  for (int v = 0; v < disk.num_vertices(); ++v) {
    boundary += topology.is_boundary_vertex(v);
    fixed0 += loop_only[v];
    fixed1 += one_ring[v];
    if (loop_only[v]) {
      EXPECT_TRUE(topology.is_boundary_vertex(v));
    }
  }
  EXPECT_EQ(fixed0, boundary);
  EXPECT_GT(fixed1, fixed0);
  EXPECT_LT(fixed1, disk.num_vertices());
  const std::vector<char> free = FixedBoundaryVertices(topology, 1, {true});
  EXPECT_EQ(std::count(free.begin(), free.end(), 1), 0);
}

}  // namespace
}  // namespace willmore
