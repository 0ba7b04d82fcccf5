// The solve region (willmore/solve_region.h): its energy has the mesh's
// gradient at every free vertex and differs from the mesh's W by a
// constant; a solve over it ends where the solve over the whole mesh does.
#include "willmore/solve_region.h"

#include <gtest/gtest.h>

#include <random>

#include "willmore/mesh_io.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

// `count` random free vertices of `mesh` (fixed seed).
std::vector<char> RandomFree(const TriangleMesh& mesh, int count,
                             unsigned seed) {
  std::vector<char> fixed(mesh.num_vertices(), 1);
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> pick(0, mesh.num_vertices() - 1);
  for (int i = 0; i < count; ++i) fixed[pick(random)] = 0;
  return fixed;
}

void ExpectSameGradientAndConstantOffset(const TriangleMesh& mesh,
                                         const std::vector<char>& fixed) {
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  const SolveRegion region =
      ExtractSolveRegion(mesh.positions, mesh.triangles, fixed);
  ASSERT_LT(region.mesh.num_vertices(), mesh.num_vertices());
  // The region is a valid manifold mesh (margin vertices split).
  const MeshTopology topology = BuildTopology(region.mesh);
  const WillmoreEnergy region_energy(topology, EnergyOptions());
  TriangleMesh moved = mesh;
  TriangleMesh region_moved = region.mesh;
  std::mt19937 random(1);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (int s = 0; s < region.mesh.num_vertices(); ++s) {
    if (region.fixed[s]) continue;
    const Eigen::Vector3d d(jitter(random), jitter(random), jitter(random));
    region_moved.positions.col(s) += d;
    moved.positions.col(region.mesh_vertex[s]) += d;
  }
  Eigen::Matrix3Xd g, region_g;
  const double offset_before = energy.Evaluate(mesh.positions) -
                               region_energy.Evaluate(region.mesh.positions);
  const double offset_after =
      energy.Evaluate(moved.positions, &g) -
      region_energy.Evaluate(region_moved.positions, &region_g);
  EXPECT_NEAR(offset_after, offset_before, 1e-9 * std::abs(offset_before));
  int free = 0;
  for (int s = 0; s < region.mesh.num_vertices(); ++s) {
    if (region.fixed[s]) continue;
    ++free;
    EXPECT_LT((region_g.col(s) - g.col(region.mesh_vertex[s])).norm(),
              1e-12 * (1 + g.col(region.mesh_vertex[s]).norm()))
        << s;
  }
  int mesh_free = 0;
  for (char f : fixed) mesh_free += !f;
  EXPECT_EQ(free, mesh_free);
}

TEST(SolveRegionTest, ClosedMeshSameGradientAtTheFreeVertices) {
  TriangleMesh sphere = Icosphere(4);
  PerturbVertices(0.005, 2, &sphere);
  ExpectSameGradientAndConstantOffset(sphere, RandomFree(sphere, 30, 3));
}

// Random free vertices on a real mesh make regions that touch at single
// vertices: those are split, and the result is still exact.
TEST(SolveRegionTest, PinchedMarginsAreSplit) {
  const TriangleMesh spot =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/spot.obj");
  const std::vector<char> fixed = RandomFree(spot, 120, 5);
  const SolveRegion region =
      ExtractSolveRegion(spot.positions, spot.triangles, fixed);
  int copies = region.mesh.num_vertices();
  std::vector<char> seen(spot.num_vertices(), 0);
  for (int v : region.mesh_vertex) {
    copies -= !seen[v];
    seen[v] = 1;
  }
  EXPECT_GT(copies, 0) << "no vertex was split: the test lost its case";
  ExpectSameGradientAndConstantOffset(spot, fixed);
}

// An open mesh under the fixed convention: the boundary does not count in
// the mesh and does not count in the region.
TEST(SolveRegionTest, FixedBoundaryConvention) {
  TriangleMesh pipe = TorusPipe(1, 0.3, 12, 24, 3);
  PerturbVertices(0.002, 4, &pipe);
  std::vector<char> fixed(pipe.num_vertices(), 1);
  for (int v = 0; v < 12 * 3; ++v) fixed[v] = 0;  // the ring next to one end
  ExpectSameGradientAndConstantOffset(pipe, fixed);
}

// The solve over the region and over the whole mesh reach the same W (the
// whole mesh's W is reported), and move only the free vertices.
TEST(SolveRegionTest, MinimizeOverTheRegionMatchesTheWholeMesh) {
  TriangleMesh sphere = Icosphere(4);
  PerturbVertices(0.01, 6, &sphere);
  std::vector<char> fixed(sphere.num_vertices(), 1);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (sphere.positions(2, v) > 0.8) fixed[v] = 0;  // a cap
  }
  const MeshTopology topology = BuildTopology(sphere);
  const WillmoreEnergy energy(topology, EnergyOptions());
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  options.num_threads = 1;
  StoppingRules rules;
  rules.max_iterations = 100;
  Eigen::Matrix3Xd whole = sphere.positions, part = sphere.positions;
  const SolveSummary a = Minimize(energy, fixed, options, rules, &whole);
  // Progress reports the whole mesh's W, as the trace does, not the
  // region's.
  std::vector<double> reported;
  rules.on_progress = [&reported](const ProgressUpdate& update) {
    reported.push_back(update.record.W);
  };
  bool restricted = false;
  const SolveSummary b =
      MinimizeOverFreeRegion(sphere, energy, EnergyOptions(), fixed, options,
                             rules, &part, &restricted);
  EXPECT_TRUE(restricted);
  ASSERT_FALSE(reported.empty());
  EXPECT_NEAR(reported.front(), a.initial_W, 1e-9 * a.initial_W);
  EXPECT_NEAR(reported.back(), b.trace.back().W, 1e-9 * a.initial_W);
  EXPECT_NEAR(b.initial_W, a.initial_W, 1e-9 * a.initial_W);
  EXPECT_NEAR(b.final_W, energy.Evaluate(part), 1e-9 * b.final_W);
  EXPECT_NEAR(b.final_W, a.final_W, 1e-6 * a.initial_W);
  EXPECT_LT((part - whole).cwiseAbs().maxCoeff(), 1e-4);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(part.col(v), sphere.positions.col(v)) << v;
    }
  }
}

}  // namespace
}  // namespace willmore
