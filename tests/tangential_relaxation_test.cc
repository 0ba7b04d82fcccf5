// Tangential relaxation and the minimisation that relaxes where the
// collapse guard stops it.
#include "willmore/tangential_relaxation.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <utility>

#include "test_util.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

// A flat patch with its interior vertices shaken within the plane: the
// relaxation keeps it in the plane (the normal is the plane's), holds the
// boundary, and evens the triangles out.
TEST(RelaxTangentiallyTest, KeepsAFlatPatchFlatAndEvensItsTriangles) {
  TriangleMesh patch = RegularPolygonFan(6);
  for (int k = 0; k < 2; ++k) patch = SubdivideMidpoint(patch);
  const MeshTopology topology = BuildTopology(patch);
  std::vector<char> fixed(patch.num_vertices(), 0);
  std::mt19937 random(4);
  std::uniform_real_distribution<double> shake(-0.04, 0.04);
  for (int v = 0; v < patch.num_vertices(); ++v) {
    fixed[v] = topology.is_boundary_vertex(v);
    if (fixed[v]) continue;
    patch.positions(0, v) += shake(random);
    patch.positions(1, v) += shake(random);
  }
  Eigen::Matrix3Xd x = patch.positions;
  RelaxTangentially(patch.triangles, fixed, 10, 0.5, &x);
  EXPECT_LT(x.row(2).cwiseAbs().maxCoeff(), 1e-15);
  for (int v = 0; v < patch.num_vertices(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(x.col(v), patch.positions.col(v));
    }
  }
  EXPECT_GT(SmallestTriangleAngle(x, patch.triangles),
            1.5 * SmallestTriangleAngle(patch.positions, patch.triangles));
}

// On the unit sphere the vertices leave it only at second order in the
// edge length.
TEST(RelaxTangentiallyTest, StaysNearACurvedSurface) {
  const TriangleMesh sphere = Icosphere(3);
  const double h =
      SummarizeEdgeLengths(sphere.positions, sphere.triangles).median;
  Eigen::Matrix3Xd x = sphere.positions;
  RelaxTangentially(sphere.triangles,
                    std::vector<char>(sphere.num_vertices(), 0), 5, 0.5, &x);
  double largest = 0;
  for (int v = 0; v < x.cols(); ++v)
    largest = std::max(largest, std::abs(x.col(v).norm() - 1));
  EXPECT_LT(largest, h * h);
  EXPECT_GT((x - sphere.positions).norm(), 0);
}

// The tangent planes do not depend on the faces' orientation: with half of
// a noisy sphere's faces turned (corners 1 and 2 swapped, so each turned
// normal is the exact negative), every vertex star is oriented on its own
// and the relaxation moves every vertex exactly as on the oriented mesh.
// (Normals summed with the faces' own orientations cancel there.)
TEST(RelaxTangentiallyTest, IsTheSameWhateverTheFacesOrientation) {
  TriangleMesh sphere = Icosphere(2);
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, 0.02);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) sphere.positions(k, v) += noise(random);
  TriangleMesh turned = sphere;
  for (int f = 0; f < turned.triangles.cols(); f += 2)
    std::swap(turned.triangles(1, f), turned.triangles(2, f));
  const std::vector<char> fixed(sphere.num_vertices(), 0);
  Eigen::Matrix3Xd x = sphere.positions, y = sphere.positions;
  RelaxTangentially(sphere.triangles, fixed, 5, 0.5, &x);
  RelaxTangentially(turned.triangles, fixed, 5, 0.5, &y);
  EXPECT_GT((x - sphere.positions).norm(), 0);
  EXPECT_EQ(x, y);
}

// bob_small under the default solver stops at the collapse guard, its
// smallest angle a twentieth of the input's; in rounds that end where a
// triangle would fall below half the input's smallest angle, each followed
// by a relaxation, the minimisation lowers W and keeps its triangles sound,
// and ends when the rounds stop lowering W rather than at the guard.
TEST(MinimizeRelaxingOnCollapseTest, RoundsKeepHalfTheSmallestAngle) {
  const std::string path =
      std::string(WILLMORE_SHARED_MESHES) + "/bob_small.off";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " is not here";
  const TriangleMesh bob = ReadMesh(path);
  const EnergyOptions energy_options;
  const WillmoreEnergy energy(BuildTopology(bob), energy_options);
  const std::vector<char> fixed(bob.num_vertices(), 0);
  SolverOptions options;
  options.solver = SolverKind::kPreconditionedLbfgs;
  Eigen::Matrix3Xd stopped = bob.positions, relaxed = bob.positions;
  const SolveSummary guard =
      MinimizeRelaxingOnCollapse(bob, energy, energy_options, fixed, options,
                                 StoppingRules(), 0, &stopped);
  const SolveSummary on =
      MinimizeRelaxingOnCollapse(bob, energy, energy_options, fixed, options,
                                 StoppingRules(), 100, &relaxed);
  const double input_angle =
      SmallestTriangleAngle(bob.positions, bob.triangles);
  ASSERT_EQ(guard.termination, Termination::kEdgeCollapse);
  EXPECT_LT(SmallestTriangleAngle(stopped, bob.triangles), 0.1 * input_angle);
  EXPECT_NE(on.termination, Termination::kEdgeCollapse) << on.message;
  EXPECT_GE(SmallestTriangleAngle(relaxed, bob.triangles), 0.5 * input_angle);
  EXPECT_EQ(on.final_W, energy.Evaluate(relaxed));
  EXPECT_EQ(on.initial_W, energy.Evaluate(bob.positions));
  EXPECT_LT(on.final_W, 0.4 * on.initial_W);
  EXPECT_GT(on.trace.size(), guard.trace.size());
  for (size_t k = 1; k < on.trace.size(); ++k)
    EXPECT_GT(on.trace[k].iteration, on.trace[k - 1].iteration);
  EXPECT_LE(on.trace.back().iteration, StoppingRules().max_iterations);
}

// The figure-8 Klein bottle thins its triangles under W without an edge
// reaching the collapse guard: after 300 iterations the smallest angle is a
// seventeenth of the input's.  Redone from the input in rounds that each
// end at half the input's smallest angle, it keeps that half and still
// lowers W more than sixfold.
TEST(MinimizeRelaxingOnCollapseTest,
     ThinningWithoutACollapseIsRedoneAtTheFloor) {
  const TriangleMesh klein = KleinBottle(3, 48, 24);
  const EnergyOptions energy_options;
  const WillmoreEnergy energy(BuildTopology(klein), energy_options);
  const std::vector<char> fixed(klein.num_vertices(), 0);
  SolverOptions options;
  options.solver = SolverKind::kPreconditionedLbfgs;
  StoppingRules rules;
  rules.max_iterations = 300;
  Eigen::Matrix3Xd thinned = klein.positions, redone = klein.positions;
  const SolveSummary first = MinimizeRelaxingOnCollapse(
      klein, energy, energy_options, fixed, options, rules, 100, &thinned);
  const SolveSummary floor = MinimizeRelaxingOnCollapse(
      klein, energy, energy_options, fixed, options, rules, 100, &redone,
      /*redo_where_thinned=*/true);
  const double input_angle =
      SmallestTriangleAngle(klein.positions, klein.triangles);
  ASSERT_NE(first.termination, Termination::kEdgeCollapse);
  EXPECT_LT(SmallestTriangleAngle(thinned, klein.triangles), 0.1 * input_angle);
  EXPECT_GE(SmallestTriangleAngle(redone, klein.triangles), 0.5 * input_angle);
  EXPECT_NE(floor.termination, Termination::kEdgeCollapse) << floor.message;
  EXPECT_EQ(floor.final_W, energy.Evaluate(redone));
  EXPECT_LT(floor.final_W, 0.15 * floor.initial_W);
  EXPECT_NE(floor.message.find("redone from the input"), std::string::npos);
  // The rounds after the redo have max_iterations of their own.
  EXPECT_LE(floor.trace.back().iteration, 2 * rules.max_iterations + 1);
}

// At W's global minimum thin triangles are the surface's: the free
// cathead's minimiser is a flat polygon (the paper's Figure), reached at
// W ~ 1e-9 with a smallest angle a thirteenth of the input's, and the
// redo leaves it as it is.
TEST(MinimizeRelaxingOnCollapseTest, ThinTrianglesAtWZeroAreKept) {
  const std::string path = std::string(WILLMORE_DATA_DIR) + "/cathead-jtem.obj";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " is not here";
  const TriangleMesh cathead = ReadMesh(path);
  EnergyOptions energy_options;
  energy_options.boundary = BoundaryMode::kFree;
  const WillmoreEnergy energy(BuildTopology(cathead), energy_options);
  const std::vector<char> fixed(cathead.num_vertices(), 0);
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  StoppingRules rules;
  rules.max_iterations = 400;
  Eigen::Matrix3Xd x = cathead.positions;
  const SolveSummary summary = MinimizeRelaxingOnCollapse(
      cathead, energy, energy_options, fixed, options, rules, 100, &x,
      /*redo_where_thinned=*/true);
  EXPECT_LT(summary.final_W, 1e-6);
  EXPECT_LT(SmallestTriangleAngle(x, cathead.triangles),
            0.5 * SmallestTriangleAngle(cathead.positions, cathead.triangles));
  EXPECT_EQ(summary.message.find("redone"), std::string::npos);
}

}  // namespace
}  // namespace willmore
