// Newton's method on the exact Hessian (--solver=newton): convergence to
// machine precision, its quadratic tail, and its refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "willmore/errors.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/surface_constraints.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

double FreeGradientNorm(const WillmoreEnergy& energy,
                        const std::vector<char>& fixed,
                        const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd g;
  energy.Evaluate(x, &g);
  double sum = 0;
  for (int v = 0; v < x.cols(); ++v) {
    if (!fixed[v]) sum += g.col(v).squaredNorm();
  }
  return std::sqrt(sum);
}

SolveSummary SolveByNewton(const WillmoreEnergy& energy,
                           const std::vector<char>& fixed,
                           Eigen::Matrix3Xd* x) {
  SolverOptions options;
  options.solver = SolverKind::kNewton;
  options.num_threads = 1;
  StoppingRules rules;
  rules.max_iterations = 40;
  return Minimize(energy, fixed, options, rules, x);
}

// The relative |grad W| of the accepted records, in order.
std::vector<double> AcceptedGradients(const SolveSummary& summary) {
  std::vector<double> out;
  const double first = summary.trace.front().gradient_norm;
  for (const IterationRecord& r : summary.trace) {
    if (r.accepted) out.push_back(r.gradient_norm / first);
  }
  return out;
}

// The icosahedron split linearly three times (ico4's little sibling, 642
// vertices): Newton reaches the round sphere, W = 0 to roundoff, with
// |grad W| at machine precision and a quadratic tail.
TEST(NewtonTest, SubdividedIcosahedronToTheRoundSphere) {
  TriangleMesh mesh = SubdividedIcosahedron(3);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  const double g0 = FreeGradientNorm(energy, fixed, mesh.positions);
  Eigen::Matrix3Xd x = mesh.positions;
  const SolveSummary s = SolveByNewton(energy, fixed, &x);
  EXPECT_EQ(s.termination, Termination::kConvergence) << s.message;
  EXPECT_LT(s.final_W, 1e-12);
  EXPECT_LE(static_cast<int>(s.trace.size()) - 1, 12);
  EXPECT_LT(FreeGradientNorm(energy, fixed, x), 1e-10 * g0);
  // Round: every vertex at the same distance from the centroid.
  const Eigen::Vector3d center = x.rowwise().mean();
  const Eigen::VectorXd radii = (x.colwise() - center).colwise().norm();
  EXPECT_LT((radii.maxCoeff() - radii.minCoeff()) / radii.mean(), 1e-6);
  // The quadratic tail: from |grad W| below 1e-2 of its start to below
  // 1e-10 takes at most three accepted steps (linear convergence at the
  // best rate seen from the other solvers, 0.1 a step, would take eight).
  const std::vector<double> g = AcceptedGradients(s);
  int first_small = -1, first_tiny = -1;
  for (int k = 0; k < static_cast<int>(g.size()); ++k) {
    if (first_small < 0 && g[k] < 1e-2) first_small = k;
    if (first_tiny < 0 && g[k] < 1e-10) first_tiny = k;
  }
  ASSERT_GE(first_small, 0);
  ASSERT_GE(first_tiny, 0);
  EXPECT_LE(first_tiny - first_small, 3);
}

// A noisy sphere (the indefinite Hessian far from the minimum).
TEST(NewtonTest, NoisySphereToMachinePrecision) {
  TriangleMesh mesh = NoisyIcosphere(3, 0.03, 1);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  const double W0 = energy.Evaluate(mesh.positions);
  ASSERT_GT(W0, 10);
  const double g0 = FreeGradientNorm(energy, fixed, mesh.positions);
  Eigen::Matrix3Xd x = mesh.positions;
  const SolveSummary s = SolveByNewton(energy, fixed, &x);
  EXPECT_EQ(s.termination, Termination::kConvergence) << s.message;
  EXPECT_LT(s.final_W, 1e-10);
  EXPECT_LT(FreeGradientNorm(energy, fixed, x), 1e-10 * g0);
  // Nothing held: the result keeps the input's centroid and size.
  EXPECT_LT((x.rowwise().mean() - mesh.positions.rowwise().mean()).norm(),
            1e-9);
}

// A fixed boundary with held vertices: a cap of the unit sphere (the
// icosphere below z = -0.3 cut away) whose boundary and the ring next to it
// are held (G1) and whose other vertices are pushed off the sphere
// radially.  The
// sphere is the minimum, and Newton must find it from the held data alone.
TEST(NewtonTest, FixedBoundaryCapBackOntoTheSphere) {
  const TriangleMesh sphere = Icosphere(3);
  std::vector<char> cut(sphere.num_triangles(), 0);
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    for (int s = 0; s < 3; ++s)
      cut[t] |= sphere.positions(2, sphere.triangles(s, t)) < -0.3;
  }
  TriangleMesh cap = RemoveTriangles(sphere, cut);
  const MeshTopology topology = BuildTopology(cap);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  std::vector<char> fixed(cap.num_vertices(), 0);
  for (int v = 0; v < cap.num_vertices(); ++v)
    fixed[v] = topology.is_boundary_vertex(v);
  const std::vector<char> boundary = fixed;
  for (int v = 0; v < cap.num_vertices(); ++v) {
    if (!boundary[v]) continue;
    for (int r = topology.ring_offsets[v]; r < topology.ring_offsets[v + 1];
         ++r)
      fixed[topology.ring_neighbors[r]] = 1;
  }
  // Radially (tangential noise would make some edges non-Delaunay on the
  // way back, where W has kinks that no gradient method passes).
  TriangleMesh noise = cap, pushed = cap;
  noise.positions.setZero();
  PerturbVertices(0.03, 6, &noise);
  for (int v = 0; v < cap.num_vertices(); ++v) {
    if (!fixed[v]) pushed.positions.col(v) *= 1 + noise.positions(0, v);
  }
  EnergyOptions energy_options;
  energy_options.boundary = BoundaryMode::kFixed;
  const WillmoreEnergy energy(topology, energy_options);
  ASSERT_GT(energy.Evaluate(pushed.positions), 1);
  const double g0 = FreeGradientNorm(energy, fixed, pushed.positions);
  Eigen::Matrix3Xd x = pushed.positions;
  const SolveSummary s = SolveByNewton(energy, fixed, &x);
  EXPECT_EQ(s.termination, Termination::kConvergence) << s.message;
  EXPECT_LT(s.final_W, 1e-10);
  EXPECT_LT(FreeGradientNorm(energy, fixed, x), 1e-10 * g0);
  double largest = 0;
  for (int v = 0; v < cap.num_vertices(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ((x.col(v) - pushed.positions.col(v)).norm(), 0);
    } else {
      largest = std::max(largest, std::abs(x.col(v).norm() - 1));
    }
  }
  EXPECT_LT(largest, 1e-6);
}

// Under area and volume constraints: a noisy sphere held at its area
// (and, separately, at its volume) has the round sphere of that area
// (volume) as its minimum, W = 0 with no pressure or tension.  Newton in
// the tangent space keeps the measure to roundoff at every iterate and
// reaches the sphere to machine precision.
TEST(NewtonTest, NoisySphereAtFixedAreaOrVolume) {
  const TriangleMesh mesh = NoisyIcosphere(3, 0.03, 2);
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const std::vector<char> fixed(mesh.num_vertices(), 0);
  for (int which = 0; which < 2; ++which) {
    ConstraintRequest request;
    (which == 0 ? request.keep_area : request.keep_volume) = true;
    const SurfaceConstraints targets =
        ConstraintsForMesh(request, mesh.positions, mesh.triangles, "sphere");
    const ConstraintProjector projector(mesh.triangles, fixed, targets);
    SolverOptions options;
    options.solver = SolverKind::kNewton;
    options.num_threads = 1;
    StoppingRules rules;
    rules.max_iterations = 40;
    Eigen::Matrix3Xd x = mesh.positions;
    const SolveSummary s =
        Minimize(energy, fixed, options, rules, &x, &projector);
    EXPECT_EQ(s.termination, Termination::kConvergence) << s.message;
    EXPECT_LT(s.final_W, 1e-10) << which;
    ASSERT_TRUE(s.constraints.has_value());
    EXPECT_LT(s.constraints->relative_violation, 1e-12);
    const double measure = which == 0
                               ? AreaAndGradient(x, mesh.triangles, nullptr)
                               : VolumeAndGradient(x, mesh.triangles, nullptr);
    const double target = which == 0 ? *targets.area : *targets.volume;
    EXPECT_NEAR(measure, target, 1e-12 * target);
  }
}

}  // namespace
}  // namespace willmore
