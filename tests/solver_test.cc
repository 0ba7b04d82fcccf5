// The paper's examples and the solvers' contracts, on small meshes.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>

#include "ceres_driver.h"
#include "nested_dissection.h"
#include "test_util.h"
#include "willmore/flow.h"
#include "willmore/linearized_operator.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/minimizer.h"
#include "willmore/polygon_soup.h"
#include "willmore/shapes.h"
#include "willmore/solver_comparison.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"

namespace willmore {
namespace {

TriangleMesh Ico4() { return SubdividedIcosahedron(4); }

// R / r of a torus around the z axis from the extent of its vertices: the
// largest distance to the axis is R + r, the smallest R - r, so
// (hi + lo) / (hi - lo) = R / r.
double AspectRatio(const Eigen::Matrix3Xd& x) {
  double lo = 1e300, hi = 0;
  for (int v = 0; v < x.cols(); ++v) {
    const double radius = x.col(v).head<2>().norm();
    lo = std::min(lo, radius);
    hi = std::max(hi, radius);
  }
  return (hi + lo) / (hi - lo);
}

// Up to W's roundoff: near W = 0 newton accepts steps that lower |grad W|
// while W, a sum of 2 beta over every edge less 2 pi |V|, moves within the
// roundoff of that sum (1e-13 on these meshes).
void ExpectNeverRises(const SolveSummary& summary, const std::string& what) {
  double previous = summary.trace.front().W;
  for (const IterationRecord& r : summary.trace) {
    if (!r.accepted) continue;
    EXPECT_LE(r.W, previous + 1e-9 * std::abs(previous) + 1e-12)
        << what << " at iteration " << r.iteration;
    previous = r.W;
  }
}

TEST(SolverTest, Ico4FlowsToARoundSphereWithTheSemiImplicitScheme) {
  TriangleMesh mesh = Ico4();
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  // An icosahedron split k times flat has W = 4 pi (2^k - 1) (the closed
  // form of the issue): ico4's is 60 pi.
  EXPECT_NEAR(energy.Evaluate(mesh.positions), 60 * M_PI, 1e-12 * 60 * M_PI);
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  SolverOptions options;  // the default: semi-implicit
  StoppingRules rules;
  rules.max_iterations = 30;
  const SolveSummary summary =
      Minimize(energy, fixed, options, rules, &mesh.positions);
  EXPECT_LT(summary.final_W, 1e-7);
  EXPECT_LT(energy.Evaluate(mesh.positions), 1e-7);
  ExpectNeverRises(summary, "semi-implicit");
  // A round sphere: all vertices at one distance from their centroid.
  const Eigen::Vector3d centre = mesh.positions.rowwise().mean();
  const Eigen::VectorXd radii =
      (mesh.positions.colwise() - centre).colwise().norm();
  EXPECT_LT((radii.maxCoeff() - radii.minCoeff()) / radii.mean(), 1e-3);
}

TEST(SolverTest, Ico4ReachesTheTargetWithACeresSolver) {
  TriangleMesh mesh = Ico4();
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  SolverOptions options;
  options.solver = SolverKind::kGradientNcg;
  StoppingRules rules;
  rules.max_iterations = 3000;
  rules.target_W = 1e-7;
  const SolveSummary summary =
      Minimize(energy, fixed, options, rules, &mesh.positions);
  EXPECT_EQ(summary.termination, Termination::kTargetReached);
  EXPECT_LT(energy.Evaluate(mesh.positions), 1e-7);
}

// LBFGS from an inverse Hessian scaled to the last step's curvature
// (SolverOptions::lbfgs_eigenvalue_scaling) reaches the round sphere (W = 0
// on an inscribed convex polyhedron with a Delaunay triangulation) in less
// than half the iterations preconditioned-lbfgs takes from the identity;
// gradient-lbfgs, which stalls from the identity (W 0.0079 after 1903
// iterations), reaches it too.
TEST(SolverTest, LbfgsScalingReachesTheRoundSphereSooner) {
  for (const SolverKind solver :
       {SolverKind::kPreconditionedLbfgs, SolverKind::kGradientLbfgs}) {
    int iterations[2] = {0, 0};
    for (const bool scaling : {false, true}) {
      TriangleMesh mesh = Ico4();
      const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
      const std::vector<char> fixed(mesh.num_vertices(), 0);
      SolverOptions options;
      options.solver = solver;
      options.lbfgs_eigenvalue_scaling = scaling;
      StoppingRules rules;
      rules.max_iterations = 3000;
      rules.target_W = 1e-7;
      const SolveSummary summary =
          Minimize(energy, fixed, options, rules, &mesh.positions);
      iterations[scaling] = summary.trace.back().iteration;
      if (!scaling && solver == SolverKind::kGradientLbfgs) {
        EXPECT_GT(energy.Evaluate(mesh.positions), 1e-3);
        continue;
      }
      EXPECT_EQ(summary.termination, Termination::kTargetReached)
          << SolverName(solver) << " scaling " << scaling;
      EXPECT_LT(energy.Evaluate(mesh.positions), 1e-7);
    }
    EXPECT_LT(2 * iterations[1], iterations[0]) << SolverName(solver);
  }
}

// lm and dogleg with nothing but the solver named: the chord residual
// alone converges linearly (the second half of the check), so they hand
// over to newton, whose quadratic tail reaches W < 1e-7 (an inscribed
// convex polyhedron with a Delaunay triangulation has W = 0, Bobenko and
// Schroeder), and the summary names both stages.
TEST(SolverTest, TrustRegionsOnTheirDefaultsReachTheRoundSphere) {
  const TriangleMesh start = SubdividedIcosahedron(3);
  const WillmoreEnergy energy(BuildTopology(start), EnergyOptions());
  const std::vector<char> fixed(start.num_vertices(), 0);
  for (SolverKind kind :
       {SolverKind::kLevenbergMarquardt, SolverKind::kDogleg}) {
    const std::string name = SolverName(kind);
    SolverOptions options;
    options.solver = kind;
    StoppingRules rules;
    rules.max_iterations = 40;
    Eigen::Matrix3Xd x = start.positions;
    const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
    EXPECT_LT(energy.Evaluate(x), 1e-7) << name;
    EXPECT_EQ(summary.final_W, energy.Evaluate(x)) << name;
    EXPECT_EQ(summary.termination, Termination::kConvergence) << name;
    ASSERT_EQ(summary.stages.size(), 2u) << name;
    EXPECT_EQ(summary.stages[0].solver, name + " (chord)");
    EXPECT_EQ(summary.stages[0].first_iteration, 0);
    EXPECT_EQ(summary.stages[1].solver, "newton");
    EXPECT_GE(summary.stages[1].first_iteration, 3) << name;
    EXPECT_NE(summary.message.find("then newton"), std::string::npos)
        << summary.message;
    ExpectNeverRises(summary, name);

    options.newton_hand_over = false;
    Eigen::Matrix3Xd alone = start.positions;
    const SolveSummary trust_region_only =
        Minimize(energy, fixed, options, rules, &alone);
    EXPECT_TRUE(trust_region_only.stages.empty()) << name;
    EXPECT_GT(energy.Evaluate(alone), 1e-4) << name;
  }
}

// With vertices held the trust region runs alone: restorations come to
// cone points, which it passes and newton does not.
TEST(SolverTest, TrustRegionsKeepTheChordResidualWhereVerticesAreHeld) {
  TriangleMesh mesh = SubdividedIcosahedron(2);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  std::vector<char> fixed(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    fixed[v] = mesh.positions(2, v) < 0;
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  StoppingRules rules;
  rules.max_iterations = 20;
  const SolveSummary summary =
      Minimize(energy, fixed, options, rules, &mesh.positions);
  EXPECT_TRUE(summary.stages.empty());
  EXPECT_LT(summary.final_W, summary.initial_W);
}

TEST(SolverTest, ProgressTurnsLinearWhenDecreasesStopShrinkingFast) {
  auto trace = [](std::vector<std::pair<double, bool>> records) {
    std::vector<IterationRecord> out;
    for (const auto& [W, accepted] : records) {
      IterationRecord r;
      r.iteration = static_cast<int>(out.size());
      r.W = W;
      r.accepted = accepted;
      out.push_back(r);
    }
    return out;
  };
  // lm's first steps on ico4: decreases 86.4 then 38.7.
  EXPECT_TRUE(ProgressTurnedLinear(
      trace({{188.5, true}, {102.1, true}, {63.4, true}})));
  // Quadratic: each decrease a small fraction of the one before.
  EXPECT_FALSE(
      ProgressTurnedLinear(trace({{10, true}, {1, true}, {0.99, true}})));
  // Rejected steps (W unchanged) are skipped, not counted as no progress.
  EXPECT_TRUE(ProgressTurnedLinear(
      trace({{188.5, true}, {102.1, true}, {102.1, false}, {63.4, true}})));
  // Two records are one decrease: too few to tell.
  EXPECT_FALSE(ProgressTurnedLinear(trace({{188.5, true}, {102.1, true}})));
  // No decrease: nothing to hand over on.
  EXPECT_FALSE(ProgressTurnedLinear(trace({{5, true}, {5, true}, {5, true}})));
}

// The nonzeros of the Cholesky factor of `pattern` (symmetric, any values)
// eliminated in `order`: the fill the trust region's factorisation pays.
long CholeskyFill(const Eigen::SparseMatrix<double>& pattern,
                  const std::vector<int>& order) {
  const int n = static_cast<int>(pattern.rows());
  // An SPD matrix with that pattern: the graph Laplacian plus the identity.
  std::vector<Eigen::Triplet<double>> triplets;
  for (int col = 0; col < n; ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, col); it;
         ++it) {
      if (it.row() != col) {
        triplets.emplace_back(it.row(), col, -1.0);
        triplets.emplace_back(col, col, 1.0);
      }
    }
    triplets.emplace_back(col, col, 1.0);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(n);
  for (int rank = 0; rank < n; ++rank) P.indices()[order[rank]] = rank;
  Eigen::SparseMatrix<double> permuted;
  permuted = A.twistedBy(P);
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower,
                       Eigen::NaturalOrdering<int>>
      llt(permuted);
  EXPECT_EQ(llt.info(), Eigen::Success);
  return llt.matrixL().nestedExpression().nonZeros();
}

// Nested dissection gives a permutation with far less fill than the
// icosphere's own numbering, on the term graph (the chord problem's J^T J)
// and, with graph_power 2, on its square (K^T K, the gradient equations');
// there the two-layer separators matter.
TEST(NestedDissectionTest, ReducesFillOnTheTermGraphAndItsSquare) {
  const TriangleMesh mesh = Icosphere(4);  // 2562 vertices
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const int n = mesh.num_vertices();
  std::vector<int> vertices(n);
  std::iota(vertices.begin(), vertices.end(), 0);
  const Eigen::SparseMatrix<double> K =
      LinearizedOperator(energy, mesh.positions);
  const Eigen::SparseMatrix<double> K2 = K * K;
  for (int power : {1, 2}) {
    std::vector<int> order =
        NestedDissectionOrder(energy, mesh.positions, vertices, power);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, vertices) << "not a permutation, power " << power;
    const Eigen::SparseMatrix<double>& pattern = power == 1 ? K : K2;
    const long natural = CholeskyFill(pattern, vertices);
    const long dissected = CholeskyFill(pattern, order);
    EXPECT_LT(dissected, natural / 2) << "power " << power;
    if (power == 2) {
      const std::vector<int> one_layer =
          NestedDissectionOrder(energy, mesh.positions, vertices, 1);
      EXPECT_LT(dissected, CholeskyFill(pattern, one_layer));
    }
  }
}

// The dissection's groups go to Ceres only where Ceres uses them: the trust
// region's sparse Cholesky over SuiteSparse.  Every free parameter block is
// in exactly one group, and held vertices in none.
TEST(NestedDissectionTest, OrderingGoesOnlyToSuiteSparseCholesky) {
  TriangleMesh mesh = Icosphere(2);  // 162 vertices
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  std::vector<char> fixed(mesh.num_vertices(), 0);
  fixed[0] = fixed[7] = 1;
  const int num_free = mesh.num_vertices() - 2;
  for (ResidualForm form : {ResidualForm::kChord, ResidualForm::kGradient}) {
    SolverOptions options;
    options.solver = SolverKind::kLevenbergMarquardt;
    ceres::Solver::Options ceres_options = CeresSolverOptions(options, 10);
    SetFillReducingOrdering(energy, fixed, form, &mesh.positions,
                            &ceres_options);
    ASSERT_NE(ceres_options.linear_solver_ordering, nullptr);
    const ceres::ParameterBlockOrdering& ordering =
        *ceres_options.linear_solver_ordering;
    const int blocks_per_vertex = form == ResidualForm::kGradient ? 3 : 1;
    EXPECT_EQ(ordering.NumElements(), blocks_per_vertex * num_free);
    EXPECT_GT(ordering.NumGroups(), 1);
    EXPECT_FALSE(ordering.IsMember(mesh.positions.col(0).data()));
    EXPECT_FALSE(ordering.IsMember(&mesh.positions(1, 7)));
  }
  SolverOptions eigen;
  eigen.solver = SolverKind::kDogleg;
  eigen.sparse_backend = SparseBackend::kEigen;
  SolverOptions cgnr;
  cgnr.solver = SolverKind::kLevenbergMarquardt;
  cgnr.linear_solver = TrustRegionLinearSolver::kCgnr;
  SolverOptions lbfgs;
  lbfgs.solver = SolverKind::kLbfgs;
  for (const SolverOptions& options : {eigen, cgnr, lbfgs}) {
    ceres::Solver::Options ceres_options = CeresSolverOptions(options, 10);
    SetFillReducingOrdering(energy, fixed, ResidualForm::kChord,
                            &mesh.positions, &ceres_options);
    EXPECT_EQ(ceres_options.linear_solver_ordering, nullptr)
        << SolverName(options.solver);
  }
}

// The collapse guard: a record whose shortest edge at a free vertex falls
// below min_edge_ratio of the shortest at the start stops the run with
// EDGE_COLLAPSE, and Finish puts back the best iterate before it even though
// the collapsed one may have the lower W.  Edges between held vertices do
// not count, and with the ratio 0 nothing is checked.  The default is 0.01,
// as on the command line.
// The progress rule: W given to the tracker (`known`) falls by 100, then by
// 0.01 a record.  With a window of 5 and a tolerance of 1e-3 the tracker
// stops at the first record whose last 5 steps lowered W by less than
// 1e-3 of the decrease so far (0.05 < 0.1 at record 6), with CONVERGENCE.
TEST(SolverTest, ProgressTrackerStopsWhenProgressCrawls) {
  const TriangleMesh mesh = Icosphere(1);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  for (int window : {5, 0}) {
    StoppingRules rules;
    rules.min_edge_ratio = 0;
    rules.progress_window = window;
    rules.progress_tolerance = 1e-3;
    SolveSummary summary;
    ProgressTracker tracker(energy, fixed, rules, &summary);
    int stopped_at = -1;
    for (int k = 0; k <= 20 && stopped_at < 0; ++k) {
      const double known[2] = {k == 0 ? 1100.0 : 1000.0 - 0.01 * (k - 1), 1};
      if (!tracker.Record(k, mesh.positions, 0, true, known)) stopped_at = k;
    }
    if (window == 5) {
      EXPECT_EQ(stopped_at, 6);
      EXPECT_EQ(summary.termination, Termination::kConvergence);
      EXPECT_NE(summary.message.find("last 5 iterations"), std::string::npos);
    } else {
      EXPECT_EQ(stopped_at, -1);
    }
  }
}

TEST(SolverTest, ProgressTrackerStopsBeforeAnEdgeCollapses) {
  EXPECT_EQ(StoppingRules().min_edge_ratio, 0.01);
  const TriangleMesh mesh = Icosphere(1);  // 42 vertices
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const int v = mesh.triangles(0, 0), u = mesh.triangles(1, 0);
  // Over the triangles' sides (mesh_measures), not the tracker's diamonds.
  const double shortest =
      SummarizeEdgeLengths(mesh.positions, mesh.triangles).shortest;
  // v moved along the edge (v, u) until that edge is 0.4 of the shortest.
  Eigen::Matrix3Xd squeezed = mesh.positions;
  const Eigen::Vector3d along = mesh.positions.col(v) - mesh.positions.col(u);
  squeezed.col(v) = mesh.positions.col(u) + 0.4 * shortest * along.normalized();

  for (double ratio : {0.5, 0.3, 0.0}) {
    StoppingRules rules;
    rules.min_edge_ratio = ratio;
    SolveSummary summary;
    const std::vector<char> fixed(mesh.num_vertices(), 0);
    ProgressTracker tracker(energy, fixed, rules, &summary);
    ASSERT_TRUE(tracker.Record(0, mesh.positions, 0, true));
    const bool go_on = tracker.Record(1, squeezed, 0, true);
    Eigen::Matrix3Xd result = squeezed;
    tracker.Finish(&result);
    if (ratio == 0.5) {
      EXPECT_FALSE(go_on);
      EXPECT_EQ(summary.termination, Termination::kEdgeCollapse);
      EXPECT_NE(summary.message.find("a smallest edge ratio of 0 goes on"),
                std::string::npos);
      EXPECT_TRUE(summary.restored_best_iterate);
      EXPECT_EQ(result, mesh.positions);
    } else {
      EXPECT_TRUE(go_on) << ratio;
      EXPECT_TRUE((summary.termination == Termination::kNone))
          << summary.termination;
    }
  }
  // A yardstick set before the first record (a resumed flow's) is used from
  // that record on.
  {
    StoppingRules rules;
    rules.min_edge_ratio = 0.5;
    SolveSummary summary;
    const std::vector<char> fixed(mesh.num_vertices(), 0);
    ProgressTracker tracker(energy, fixed, rules, &summary);
    tracker.set_reference_edge(shortest);
    EXPECT_FALSE(tracker.Record(0, squeezed, 0, true));
    EXPECT_EQ(summary.termination, Termination::kEdgeCollapse);
    ProgressTracker fresh(energy, fixed, rules, &summary);
    ASSERT_TRUE(fresh.Record(0, squeezed, 0, true));
    EXPECT_NEAR(fresh.reference_edge(), 0.4 * shortest, 1e-12);
  }
  // Held at both ends, the squeezed edge is not watched.
  std::vector<char> fixed(mesh.num_vertices(), 0);
  fixed[v] = fixed[u] = 1;
  StoppingRules rules;
  rules.min_edge_ratio = 0.5;
  SolveSummary summary;
  ProgressTracker tracker(energy, fixed, rules, &summary);
  ASSERT_TRUE(tracker.Record(0, mesh.positions, 0, true));
  EXPECT_TRUE(tracker.Record(1, squeezed, 0, true));
}

// Every solver, a few iterations on a noisy sphere: W recomputed from the
// positions never rises over an accepted step, and the result is the best
// iterate seen.
TEST(SolverTest, EnergyNeverRisesForAnySolver) {
  TriangleMesh start = Icosphere(2);
  PerturbVertices(0.03, 5, &start);
  const WillmoreEnergy energy(BuildTopology(start), EnergyOptions());
  const std::vector<char> fixed(start.num_vertices(), 0);
  for (const std::string& name : SolverNames()) {
    for (ResidualForm form : {ResidualForm::kChord, ResidualForm::kScalar,
                              ResidualForm::kGradient}) {
      SolverOptions options;
      ASSERT_TRUE(ParseSolver(name, &options.solver));
      if (!IsCeresProblemSolver(options.solver) && form != ResidualForm::kChord)
        continue;
      if (form == ResidualForm::kGradient &&
          !IsTrustRegionSolver(options.solver))
        continue;
      options.residual = form;
      StoppingRules rules;
      rules.max_iterations = 15;
      Eigen::Matrix3Xd x = start.positions;
      const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
      const std::string what = name + "/" + ResidualFormName(form);
      ExpectNeverRises(summary, what);
      EXPECT_LT(summary.final_W, summary.initial_W) << what;
      double best = summary.initial_W;
      for (const IterationRecord& r : summary.trace) best = std::min(best, r.W);
      EXPECT_LE(summary.final_W, best + 1e-12) << what;
      EXPECT_EQ(summary.final_W, energy.Evaluate(x)) << what;
    }
  }
}

// A torus grid along its curvature lines: every quad is a cyclic trapezoid,
// so 288 diamonds are exactly cocircular.  Nothing turns to NaN, a solver
// that relies on the singular rule reports STALLED rather than convergence,
// and dogleg on the chord residual makes progress.
TEST(SolverTest, CocircularTorusGridStallsHonestlyAndChordDoglegMoves) {
  const TriangleMesh torus = TorusOfRevolution(1, 0.3, 12, 24);
  const WillmoreEnergy energy(BuildTopology(torus), EnergyOptions());
  ASSERT_GT(energy.Statistics(torus.positions).cocircular_edges, 100);
  const std::vector<char> fixed(torus.num_vertices(), 0);
  for (const std::string& name : SolverNames()) {
    SolverOptions options;
    ASSERT_TRUE(ParseSolver(name, &options.solver));
    StoppingRules rules;
    rules.max_iterations = 30;
    Eigen::Matrix3Xd x = torus.positions;
    const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
    EXPECT_TRUE(x.allFinite()) << name;
    EXPECT_TRUE(std::isfinite(summary.final_W)) << name;
    // The trust regions on the chord residual move off the cocircular
    // start; every gradient-driven solver (line search, GradientProblem,
    // the semi-implicit flow) sees a zero gradient there and must say
    // STALLED, not CONVERGENCE.
    if (options.solver == SolverKind::kDogleg ||
        options.solver == SolverKind::kLevenbergMarquardt) {
      EXPECT_LT(summary.final_W, 0.8 * summary.initial_W) << name;
    } else if (options.solver == SolverKind::kNewton ||
               options.solver == SolverKind::kPreconditionedLbfgs ||
               options.solver == SolverKind::kPreconditionedNcg) {
      // Newton accepts steps that lower |grad W| within W's roundoff, and
      // the preconditioned variables' round trip x = A^{-1} (A x) is exact
      // only to roundoff.
      EXPECT_EQ(summary.termination, Termination::kStalled) << name;
      EXPECT_NEAR(summary.final_W, summary.initial_W, 1e-13 * summary.initial_W)
          << name;
    } else {
      EXPECT_EQ(summary.termination, Termination::kStalled) << name;
      EXPECT_EQ(summary.final_W, summary.initial_W) << name;
    }
  }
}

// A planar grid of squares, each cut by a diagonal (every diagonal diamond
// exactly cocircular), bent into a paraboloid and held at its boundary:
// every solver stays finite, none "converges" without lowering W.
TEST(SolverTest, CocircularSquareGridStaysFinite) {
  TriangleMesh grid;
  const int n = 8;
  grid.positions.resize(3, (n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) grid.positions.col(i * (n + 1) + j) << i, j, 0;
  }
  grid.triangles.resize(3, 2 * n * n);
  for (int i = 0, f = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1, c = b + 1, d = a + 1;
      grid.triangles.col(f++) << a, b, c;
      grid.triangles.col(f++) << a, c, d;
    }
  }
  const MeshTopology flat_topology = BuildTopology(grid);
  const WillmoreEnergy flat(flat_topology, EnergyOptions());
  EXPECT_GE(flat.Statistics(grid.positions).cocircular_edges, n * n - 4 * n);
  for (int v = 0; v < grid.num_vertices(); ++v) {
    const Eigen::Vector3d p = grid.positions.col(v);
    grid.positions(2, v) =
        0.05 * ((p.x() - 4) * (p.x() - 4) + (p.y() - 4) * (p.y() - 4));
  }
  const MeshTopology topology = BuildTopology(grid);
  const WillmoreEnergy energy(topology, EnergyOptions());
  const std::vector<char> fixed =
      FixedVerticesFor(topology, EnergyOptions(), 1);
  for (const std::string& name : SolverNames()) {
    SolverOptions options;
    ASSERT_TRUE(ParseSolver(name, &options.solver));
    StoppingRules rules;
    rules.max_iterations = 20;
    Eigen::Matrix3Xd x = grid.positions;
    const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
    EXPECT_TRUE(x.allFinite()) << name;
    EXPECT_LT(summary.final_W, summary.initial_W) << name;
  }
}

// The paper's torus: a coarse torus of revolution subdivided linearly
// twice flows by backward Euler with W falling at every step, and it
// fattens: R/r falls from 3.76 toward the Clifford torus's sqrt 2 (2.41
// after these 15 steps), never below it.
TEST(FlowTest, CoarseTorusFattens) {
  const TriangleMesh torus =
      SubdivideMidpoint(SubdivideMidpoint(TorusOfRevolution(1, 0.25, 6, 12)));
  const WillmoreEnergy energy(BuildTopology(torus), EnergyOptions());
  const std::vector<char> fixed(torus.num_vertices(), 0);
  FlowOptions flow;
  flow.integrator = Integrator::kBackwardEuler;
  flow.solver.solver = SolverKind::kLevenbergMarquardt;
  flow.dt = 1e-2;
  flow.adaptive_dt = true;
  flow.inner_iterations = 5;
  StoppingRules rules;
  rules.max_iterations = 15;
  Eigen::Matrix3Xd x = torus.positions;
  const SolveSummary summary = Flow(energy, fixed, flow, rules, &x);
  ExpectNeverRises(summary, "backward Euler");
  EXPECT_LT(summary.final_W, 0.1 * summary.initial_W);
  // The Willmore torus has W = 2 * 2 pi^2.
  EXPECT_GT(summary.final_W, 4 * M_PI * M_PI - 1e-6);
  EXPECT_GT(AspectRatio(torus.positions), 3.7);
  EXPECT_LT(AspectRatio(x), 2.5);
  EXPECT_GT(AspectRatio(x), std::sqrt(2.0));
}

// The semi-implicit step's K is frozen at the step's start; at flow's
// default dt = 0.01 on Spot (h = 0.048) its first step raises W from 571
// to about 8200.  Taking every step, the flow climbs; with the step
// control (the default) the steps that raise W are cut back, W falls at
// every step, and no step exceeds dt.
TEST(FlowTest, FixedStepsThatWouldRaiseWAreCutBack) {
  const TriangleMesh spot =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/spot.obj");
  const WillmoreEnergy energy(BuildTopology(spot), EnergyOptions());
  const std::vector<char> fixed(spot.num_vertices(), 0);
  StoppingRules rules;
  rules.max_iterations = 10;
  for (bool control : {false, true}) {
    FlowOptions flow;
    flow.dt = 0.01;
    flow.step_control = control;
    Eigen::Matrix3Xd x = spot.positions;
    const SolveSummary summary = Flow(energy, fixed, flow, rules, &x);
    double highest = 0;
    int rejected = 0;
    for (const IterationRecord& r : summary.trace) {
      highest = std::max(highest, r.W);
      rejected += !r.accepted;
      EXPECT_LE(r.step, flow.dt);
    }
    if (!control) {
      EXPECT_GT(highest, 2 * summary.initial_W);
      EXPECT_EQ(rejected, 0);
    } else {
      ExpectNeverRises(summary, "the controlled semi-implicit flow");
      EXPECT_GT(rejected, 0);
      EXPECT_LT(summary.final_W, 0.8 * summary.initial_W);
      EXPECT_EQ(summary.final_W, energy.Evaluate(x));
    }
  }
}

// Half of that torus between two fixed circular boundaries (G1).
// The default flow (10 semi-implicit steps at dt 0.01) with and without
// the tangential relaxation.  The elephant's smallest angle falls from 30
// to 6.7 degrees without it; with it the triangles stay above half the
// input's, and W ends lower (measured: 515.1 against 696.7).  On spot the
// angle never falls below half, and the relaxation never comes in: the
// same result to the bit.  The held vertices of a pipe between two circles
// stay where they were.
TEST(FlowTest, TangentialRelaxationKeepsTrianglesSound) {
  StoppingRules rules;
  rules.max_iterations = 10;
  auto flow_both_ways = [&rules](const TriangleMesh& mesh,
                                 Eigen::Matrix3Xd* plain,
                                 Eigen::Matrix3Xd* relaxed) {
    const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
    const std::vector<char> fixed(mesh.num_vertices(), 0);
    for (bool relax : {false, true}) {
      FlowOptions flow;
      if (relax) flow.relax_triangles = &mesh.triangles;
      Eigen::Matrix3Xd* x = relax ? relaxed : plain;
      *x = mesh.positions;
      const SolveSummary summary = Flow(energy, fixed, flow, rules, x);
      EXPECT_EQ(summary.final_W, energy.Evaluate(*x));
      EXPECT_LT(summary.final_W, 0.7 * summary.initial_W) << relax;
    }
  };
  const TriangleMesh elephant =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/elephant.off");
  Eigen::Matrix3Xd plain, relaxed;
  flow_both_ways(elephant, &plain, &relaxed);
  const WillmoreEnergy energy(BuildTopology(elephant), EnergyOptions());
  const double input_angle =
      SmallestTriangleAngle(elephant.positions, elephant.triangles);
  EXPECT_LT(SmallestTriangleAngle(plain, elephant.triangles),
            0.5 * input_angle);
  EXPECT_GT(SmallestTriangleAngle(relaxed, elephant.triangles),
            0.5 * input_angle);
  EXPECT_LT(energy.Evaluate(relaxed), energy.Evaluate(plain));

  const TriangleMesh spot =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/spot.obj");
  flow_both_ways(spot, &plain, &relaxed);
  EXPECT_EQ(plain, relaxed);

  const TriangleMesh pipe =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/pipe.obj");
  const MeshTopology topology = BuildTopology(pipe);
  const WillmoreEnergy pipe_energy(topology, EnergyOptions());
  const std::vector<char> held = FixedVerticesFor(topology, EnergyOptions(), 1);
  FlowOptions flow;
  flow.relax_triangles = &pipe.triangles;
  flow.relax_below = 2;  // relax every step: the held vertices are tested
  Eigen::Matrix3Xd x = pipe.positions;
  Flow(pipe_energy, held, flow, rules, &x);
  for (int v = 0; v < pipe.num_vertices(); ++v) {
    if (held[v]) {
      EXPECT_EQ(x.col(v), pipe.positions.col(v)) << v;
    }
  }
  EXPECT_NE(x, pipe.positions);
}

// Backward Euler's steps are nearly minimisations: on the elephant, with
// nothing to bound a step, the flow ended at the collapse guard after 16
// steps with a smallest angle of 0.84 degrees (the input's 30.0).  With the
// relaxation on, each step's inner solve ends before a triangle falls below
// half the input's smallest angle, and the flow goes on.
TEST(FlowTest, BackwardEulerStepsEndAtTheAngleFloor) {
  const TriangleMesh elephant =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/elephant.off");
  const WillmoreEnergy energy(BuildTopology(elephant), EnergyOptions());
  const std::vector<char> fixed(elephant.num_vertices(), 0);
  FlowOptions flow;
  flow.integrator = Integrator::kBackwardEuler;
  flow.solver.solver = SolverKind::kLevenbergMarquardt;
  flow.relax_triangles = &elephant.triangles;
  StoppingRules rules;
  rules.max_iterations = 20;
  Eigen::Matrix3Xd x = elephant.positions;
  const SolveSummary summary = Flow(energy, fixed, flow, rules, &x);
  const double input_angle =
      SmallestTriangleAngle(elephant.positions, elephant.triangles);
  EXPECT_NE(summary.termination, Termination::kEdgeCollapse) << summary.message;
  EXPECT_GE(static_cast<int>(summary.trace.size()), rules.max_iterations);
  EXPECT_GT(SmallestTriangleAngle(x, elephant.triangles), 0.4 * input_angle);
  EXPECT_LT(summary.final_W, 0.5 * summary.initial_W);
  EXPECT_EQ(summary.final_W, energy.Evaluate(x));
}

TEST(FlowTest, PipeBetweenFixedCircles) {
  const TriangleMesh pipe = SubdivideMidpoint(TorusPipe(1, 0.25, 8, 8, M_PI));
  const MeshTopology topology = BuildTopology(pipe);
  ASSERT_EQ(topology.num_boundary_loops(), 2);
  const WillmoreEnergy energy(topology, EnergyOptions());
  const std::vector<char> fixed =
      FixedVerticesFor(topology, EnergyOptions(), 1);
  for (Integrator integrator :
       {Integrator::kBackwardEuler, Integrator::kSemiImplicit}) {
    FlowOptions flow;
    flow.integrator = integrator;
    flow.solver.solver = SolverKind::kLevenbergMarquardt;
    flow.dt = 1e-3;
    flow.adaptive_dt = true;
    flow.inner_iterations = 5;
    StoppingRules rules;
    rules.max_iterations = 12;
    Eigen::Matrix3Xd x = pipe.positions;
    const SolveSummary summary = Flow(energy, fixed, flow, rules, &x);
    const std::string what = IntegratorName(integrator);
    ExpectNeverRises(summary, what);
    EXPECT_LT(summary.final_W, summary.initial_W) << what;
    for (int v = 0; v < pipe.num_vertices(); ++v) {
      if (fixed[v]) {
        EXPECT_EQ(x.col(v), pipe.positions.col(v)) << what;
      }
    }
  }
}

TEST(FlowTest, FixedStepForwardEulerAndSnapshots) {
  TriangleMesh mesh = Icosphere(1);
  PerturbVertices(0.02, 2, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  FlowOptions flow;
  flow.integrator = Integrator::kForwardEuler;
  flow.dt = 1e-4;
  int snapshots = 0;
  flow.snapshot_every = 2;
  flow.snapshot = [&](int, const Eigen::Matrix3Xd&) { ++snapshots; };
  StoppingRules rules;
  rules.max_iterations = 6;
  Eigen::Matrix3Xd x = mesh.positions;
  const SolveSummary summary = Flow(energy, fixed, flow, rules, &x);
  EXPECT_EQ(summary.trace.size(), 7u);
  EXPECT_EQ(snapshots, 3);
  EXPECT_LT(summary.final_W, summary.initial_W);
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// A flow stopped at a checkpoint and resumed ends at exactly the positions
// of an uninterrupted flow.
TEST(FlowTest, ResumedFlowEndsWhereAnUninterruptedOneDoes) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.03, 8, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  for (Integrator integrator :
       {Integrator::kSemiImplicit, Integrator::kBackwardEuler}) {
    FlowOptions flow;
    flow.integrator = integrator;
    flow.solver.solver = SolverKind::kLevenbergMarquardt;
    flow.dt = 1e-3;
    flow.adaptive_dt = true;
    flow.inner_iterations = 3;
    StoppingRules rules;
    rules.max_iterations = 9;
    Eigen::Matrix3Xd straight = mesh.positions;
    Flow(energy, fixed, flow, rules, &straight);

    FlowState saved;
    Eigen::Matrix3Xd saved_positions;
    flow.checkpoint_every = 4;
    flow.checkpoint = [&](const FlowState& state, const Eigen::Matrix3Xd& x) {
      if (state.step == 4) {
        saved = state;
        saved_positions = x;
      }
    };
    Eigen::Matrix3Xd first = mesh.positions;
    StoppingRules first_rules = rules;
    first_rules.max_iterations = 5;
    Flow(energy, fixed, flow, first_rules, &first);
    ASSERT_EQ(saved.step, 4);
    // The checkpoint keeps the collapse guard's yardstick from the start.
    EXPECT_NEAR(saved.reference_edge,
                SummarizeEdgeLengths(mesh.positions, mesh.triangles).shortest,
                1e-15);
    flow.checkpoint = nullptr;
    flow.resume = &saved;
    Eigen::Matrix3Xd resumed = saved_positions;
    const SolveSummary summary = Flow(energy, fixed, flow, rules, &resumed);
    EXPECT_EQ(summary.trace.front().iteration, 4);
    EXPECT_EQ(resumed, straight) << IntegratorName(integrator);
  }
}

// Every damaged or foreign checkpoint is refused with its reason: cut
// short, another file, a non-finite position or time step, and another
// mesh's connectivity with the same vertex count.
// The comparison engine: every run starts from the very positions given
// (its first record has the start's W, bit for bit) and its time to the
// target is the wall time of its first record at or below the target,
// found here by scanning the trace.
TEST(SolverComparisonTest, SameStartAndTimeToTarget) {
  TriangleMesh mesh = SubdividedIcosahedron(2);
  PerturbVertices(0.01, 3, &mesh);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  const double start_W = energy.Evaluate(mesh.positions);
  StoppingRules rules;
  rules.max_iterations = 40;
  rules.target_W = 1e-3 * start_W;
  SolverOptions options;
  options.num_threads = 1;
  int reached = 0;
  for (const char* name :
       {"semi-implicit", "dogleg", "gradient-ncg", "backward-euler"}) {
    ComparisonRunSpec spec;
    spec.name = name;
    spec.uses_residual =
        std::string(name) == "dogleg" || std::string(name) == "backward-euler";
    ComparisonRun run;
    Eigen::Matrix3Xd result;
    ASSERT_TRUE(RunComparison(energy, fixed, mesh.positions, options, rules,
                              spec, &run, &result))
        << name;
    ASSERT_FALSE(run.summary.trace.empty()) << name;
    EXPECT_EQ(run.summary.trace.front().W, start_W) << name;
    double first_below = -1;
    for (const IterationRecord& record : run.summary.trace) {
      if (record.W <= rules.target_W) {
        first_below = record.wall_time;
        break;
      }
    }
    EXPECT_EQ(run.time_to_target, first_below) << name;
    reached += first_below >= 0;
  }
  EXPECT_GE(reached, 2);  // the comparison has something to compare
}

TEST(FlowCheckpointTest, DamagedAndForeignFilesAreRefused) {
  const std::string folder = testing::MakeTemporaryFolder();
  const TriangleMesh mesh = Icosphere(1);
  const FlowState state{3, 3, 0, 0.5, 0.25};
  const std::string path = folder + "/c.bin";
  WriteFlowCheckpoint(path, mesh, state, mesh.positions);
  const std::string good = testing::ReadText(path);
  const size_t magic = std::string("willmore flow checkpoint 2\n").size();
  const size_t dt_at = magic + 8 * 4, positions_at = magic + 8 * 7;
  auto expect_refused = [&](const std::string& bytes, const char* reason,
                            const TriangleMesh& on) {
    testing::WriteText(path, bytes);
    FlowState back;
    Eigen::Matrix3Xd x;
    try {
      ReadFlowCheckpoint(path, on, &back, &x);
      ADD_FAILURE() << reason << ": accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos)
          << error.what();
      EXPECT_EQ(std::string(error.what()).rfind(path, 0), 0u);
    }
  };
  expect_refused(good.substr(0, good.size() - 8), "truncated or corrupt", mesh);
  expect_refused(good.substr(0, magic + 10), "not a willmore flow checkpoint",
                 mesh);
  expect_refused("OFF\n3 1 0\n", "not a willmore flow checkpoint", mesh);
  std::string bytes = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&bytes[positions_at + 8 * 5], &nan, 8);
  expect_refused(bytes, "non-finite positions", mesh);
  bytes = good;
  const double inf = std::numeric_limits<double>::infinity();
  std::memcpy(&bytes[dt_at], &inf, 8);
  expect_refused(bytes, "truncated or corrupt", mesh);
  // The same 42 vertices with two triangles' corners relabelled: another
  // connectivity, the same count.
  TriangleMesh other = mesh;
  std::swap(other.triangles(1, 0), other.triangles(2, 0));
  std::swap(other.triangles(1, 1), other.triangles(2, 1));
  ASSERT_EQ(other.num_vertices(), mesh.num_vertices());
  expect_refused(good, "belongs to another mesh", other);
}

TEST(FlowCheckpointTest, RoundTripAndRefusals) {
  const std::string folder = testing::MakeTemporaryFolder();
  const TriangleMesh mesh = Icosphere(1);
  const FlowState state{7, 5, 1, 0.125, 0.03125};
  const std::string path = folder + "/willmore_checkpoint_test.bin";
  WriteFlowCheckpoint(path, mesh, state, mesh.positions);
  FlowState back;
  Eigen::Matrix3Xd x;
  ReadFlowCheckpoint(path, mesh, &back, &x);
  EXPECT_EQ(back.step, 7);
  EXPECT_EQ(back.accepted_steps, 5);
  EXPECT_EQ(back.consecutive_rejections, 1);
  EXPECT_EQ(back.dt, 0.125);
  EXPECT_EQ(back.reference_edge, 0.03125);
  EXPECT_EQ(x, mesh.positions);
  EXPECT_THROW(ReadFlowCheckpoint(path, Icosphere(2), &back, &x), InputError);

  // Format 1 (no reference edge, which then reads as 0) is still read.
  std::string bytes = testing::ReadText(path);
  const std::string magic = "willmore flow checkpoint 2\n";
  ASSERT_EQ(bytes.compare(0, magic.size(), magic), 0);
  bytes[magic.size() - 2] = '1';
  bytes.erase(magic.size() + 8 * 5, 8);  // after fingerprint, 3 counts, dt
  testing::WriteText(path, bytes);
  FlowState old;
  ReadFlowCheckpoint(path, mesh, &old, &x);
  EXPECT_EQ(old.step, 7);
  EXPECT_EQ(old.dt, 0.125);
  EXPECT_EQ(old.reference_edge, 0);
  EXPECT_EQ(x, mesh.positions);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// The same mesh at 1e-6 and 1e6: the same W, and the default minimisation
// (semi-implicit, dt relative to the edge length) gives the same result up
// to scale.
TEST(SolverTest, ResultsScaleWithTheMesh) {
  TriangleMesh mesh = Icosphere(2);
  PerturbVertices(0.03, 12, &mesh);
  const MeshTopology topology = BuildTopology(mesh);
  const WillmoreEnergy energy(topology, EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  StoppingRules rules;
  rules.max_iterations = 12;
  Eigen::Matrix3Xd reference = mesh.positions;
  const SolveSummary base =
      Minimize(energy, fixed, SolverOptions(), rules, &reference);
  for (double scale : {1e-6, 1e6}) {
    Eigen::Matrix3Xd x = scale * mesh.positions;
    EXPECT_NEAR(energy.Evaluate(x), energy.Evaluate(mesh.positions),
                1e-12 * energy.Evaluate(mesh.positions));
    const SolveSummary scaled =
        Minimize(energy, fixed, SolverOptions(), rules, &x);
    EXPECT_EQ(scaled.trace.size(), base.trace.size()) << scale;
    EXPECT_NEAR(scaled.final_W, base.final_W, 1e-9 * base.initial_W) << scale;
    EXPECT_LT((x / scale - reference).norm(), 1e-9 * reference.norm()) << scale;
  }
}

// Rough starts with nearly folded diamonds (beta close to pi): a vertex
// pushed through the surface.  Every solver stays finite and lowers W.
TEST(SolverTest, NearlyFoldedDiamondsAreHandled) {
  TriangleMesh mesh = Icosphere(2);
  // Fold one diamond over: put its l next to its k, so that the triangles
  // (i, j, l) and (j, i, k) almost coincide with opposite orientations.
  const Diamond folded = BuildTopology(mesh).diamonds[7];
  mesh.positions.col(folded.l()) =
      mesh.positions.col(folded.k()) + 0.02 * Eigen::Vector3d(0.3, -0.2, 0.5);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  double max_beta = 0;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    const auto& c = term.diamond.cycle;
    max_beta = std::max(
        max_beta,
        DiamondAngle(mesh.positions.col(c[0]), mesh.positions.col(c[1]),
                     mesh.positions.col(c[2]), mesh.positions.col(c[3])));
  }
  ASSERT_GT(max_beta, 3.0);
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  for (const std::string& name : SolverNames()) {
    SolverOptions options;
    ASSERT_TRUE(ParseSolver(name, &options.solver));
    StoppingRules rules;
    rules.max_iterations = 10;
    Eigen::Matrix3Xd x = mesh.positions;
    const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
    EXPECT_TRUE(x.allFinite()) << name;
    EXPECT_LT(summary.final_W, summary.initial_W) << name;
  }
}

}  // namespace
}  // namespace willmore

namespace willmore {
namespace {

// The paper's Figure 7: the cathead with a free boundary (its loop closed by
// a vertex at infinity) flows to a flat convex polygon with W -> 0.  Dogleg
// on the chord residual (configs/cathead-free.flags) gets there; the checks
// are the shape's, not the solver's numbers: W near zero, every vertex in
// one plane, and the boundary a convex polygon in it.
TEST(PaperOutcomeTest, FreeCatheadBecomesAFlatConvexPolygon) {
  const TriangleMesh cathead =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/cathead-jtem.obj");
  const MeshTopology topology = BuildTopology(cathead);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  EnergyOptions energy_options;
  energy_options.boundary = BoundaryMode::kFree;
  const WillmoreEnergy energy(topology, energy_options);
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  options.num_threads = 1;
  StoppingRules rules;
  rules.max_iterations = 400;
  Eigen::Matrix3Xd x = cathead.positions;
  const SolveSummary s = Minimize(
      energy, std::vector<char>(cathead.num_vertices(), 0), options, rules, &x);
  EXPECT_LT(s.final_W, 1e-6) << s.message;
  const Eigen::Vector3d center = x.rowwise().mean();
  const Eigen::Matrix3Xd centered = x.colwise() - center;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centered, Eigen::ComputeFullU);
  const Eigen::Vector3d sigma = svd.singularValues();
  EXPECT_LT(sigma[2], 1e-3 * sigma[0]);
  // The boundary in the plane: every turn the same way.
  const Eigen::Vector3d e1 = svd.matrixU().col(0), e2 = svd.matrixU().col(1);
  const std::vector<int>& loop = topology.boundary_loops[0];
  const int m = static_cast<int>(loop.size());
  int left = 0, right = 0;
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d a = centered.col(loop[k]),
                          b = centered.col(loop[(k + 1) % m]),
                          c = centered.col(loop[(k + 2) % m]);
    const Eigen::Vector2d u((b - a).dot(e1), (b - a).dot(e2)),
        w((c - b).dot(e1), (c - b).dot(e2));
    const double turn = u.x() * w.y() - u.y() * w.x();
    (turn > 0 ? left : right) += 1;
  }
  EXPECT_TRUE(left == m || right == m)
      << left << " left, " << right << " right of " << m;
}

}  // namespace
}  // namespace willmore
