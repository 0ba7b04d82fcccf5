// Hole filling as a whole (FillHoles): the triangulation, the refinement
// and the Willmore fairing with G1 continuity, on holes whose true surface
// is known (a sphere), and the outer border that stays open.
#include "willmore/fill_holes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/mesh_validation.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

constexpr double kSphereRadius = 1.2;

using testing::LoopWithEdges;

// Throws unless the mesh passes the same validation as every input.
void Validate(const TriangleMesh& mesh) { CheckTriangleMesh(mesh, "filled"); }

// Largest distance of the new vertices from the sphere the surface lies on.
double LargestSphereDistance(const FillResult& result) {
  const Eigen::Vector3d centre(0, 0,
                               -std::sqrt(kSphereRadius * kSphereRadius - 1));
  double largest = 0;
  for (int v = 0; v < result.mesh.num_vertices(); ++v) {
    if (!result.new_vertex[v]) continue;
    largest = std::max(largest,
                       std::abs((result.mesh.positions.col(v) - centre).norm() -
                                kSphereRadius));
  }
  return largest;
}

// The fill with W's fairing itself (no choice of the cotan fair on known
// patches, which has its own test).
FillOptions QuietOptions() {
  FillOptions options;
  options.rules.max_iterations = 500;
  options.choose_by_patches = false;
  return options;
}

TEST(FillHolesTest, SixSidedHoleInASphereIsFilledG1AndOnTheSphere) {
  const TriangleMesh mesh = SphericalHexagon(12, 5, kSphereRadius);
  const MeshTopology topology = BuildTopology(mesh);
  const int hole = LoopWithEdges(topology, 30);
  ASSERT_GE(hole, 0);
  FillOptions options = QuietOptions();
  options.fair = false;
  const FillResult start = FillHoles(mesh, topology, {hole}, options);
  options.fair = true;
  const FillResult fair = FillHoles(mesh, topology, {hole}, options);
  EXPECT_NO_THROW(Validate(fair.mesh));
  // The patch on the sphere has W = 0 (a round sphere's vertex stars are
  // inscribed in it): the fairing drives the start's W (0.024) to roundoff,
  // which keeping the best iterate alone could not do.
  EXPECT_GT(fair.fairing.initial_W, 1e-3);
  EXPECT_LT(fair.fairing.final_W, 1e-9);
  // The round sphere is a Willmore surface: the fairing finds it, where the
  // bi-Laplace start sags (the hole's cap rises 0.085 above its border).
  const double start_error = LargestSphereDistance(start);
  const double fair_error = LargestSphereDistance(fair);
  EXPECT_GT(start_error, 5e-3);
  EXPECT_LT(fair_error, 0.25 * start_error);
  EXPECT_LT(fair_error, 2e-3);
  // G1: the dihedral angles across the border match those around it
  // (0.07 rad on this lattice); the bare flat triangulation kinks by the
  // cap's slope.
  TriangleMesh flat = mesh;
  TriangulateHoles(topology, {hole}, &flat);
  const double flat_jump =
      LargestDihedralJump(topology, hole, flat, BuildTopology(flat));
  const double fair_jump =
      LargestDihedralJump(topology, hole, fair.mesh, BuildTopology(fair.mesh));
  EXPECT_GT(flat_jump, 0.2);
  EXPECT_LT(fair_jump, 0.1 * flat_jump);
  RecordProperty("start_error", std::to_string(start_error));
  RecordProperty("fair_error", std::to_string(fair_error));
  RecordProperty("flat_jump", std::to_string(flat_jump));
  RecordProperty("largest_dihedral_jump", std::to_string(fair_jump));
  RecordProperty("new_vertices",
                 std::to_string(fair.patches[0].new_vertices.size()));
  RecordProperty("iterations", std::to_string(fair.fairing.trace.size()));
}

// The projected icosphere of 4 levels without its cap z > 0.6 (every
// triangle with a corner above it removed).
TriangleMesh SphereWithCapCut() {
  const TriangleMesh sphere = Icosphere(4);
  std::vector<char> remove(sphere.num_triangles(), 0);
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    for (int s = 0; s < 3; ++s)
      remove[t] |= sphere.positions(2, sphere.triangles(s, t)) > 0.6;
  }
  return RemoveTriangles(sphere, remove);
}

TEST(FillHolesTest, WillmoreFillIsCloserToTheSphereThanBiLaplace) {
  // A cap cut from a projected icosphere: the distances to the true
  // surface (the unit sphere, measured against a finer icosphere).
  const TriangleMesh cut = SphereWithCapCut();
  const MeshTopology topology = BuildTopology(cut);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  FillOptions options = QuietOptions();
  options.fair = false;
  const FillResult start = FillHoles(cut, topology, {0}, options);
  options.fair = true;
  const FillResult fair = FillHoles(cut, topology, {0}, options);
  const TriangleMesh truth = Icosphere(6);
  const SurfaceDistance distance(truth);
  const DistanceStatistics start_distance =
      TriangleDistances(start.mesh, AddedTriangles(start.mesh, cut), distance);
  const DistanceStatistics fair_distance =
      TriangleDistances(fair.mesh, AddedTriangles(fair.mesh, cut), distance);
  EXPECT_EQ(AddedTriangles(fair.mesh, cut).size(),
            static_cast<size_t>(fair.patches[0].num_triangles));
  EXPECT_LT(fair_distance.mean, 0.5 * start_distance.mean);
  EXPECT_LT(fair_distance.max, 0.5 * start_distance.max);
  RecordProperty("start_mean", std::to_string(start_distance.mean));
  RecordProperty("start_max", std::to_string(start_distance.max));
  RecordProperty("fair_mean", std::to_string(fair_distance.mean));
  RecordProperty("fair_max", std::to_string(fair_distance.max));
}

// FillOptions::choose_by_patches.  The sphere cap keeps W (the known
// patches of a sphere are rebuilt best by the Willmore patch).  A hole in a
// quadratic height field on a regular grid is filled by the cotan fair,
// which rebuilds every known patch of such a grid exactly (the Laplacian of
// a quadratic is constant there), and comes closer to the field than the W
// fill.
TEST(FillHolesTest, ChoiceOnKnownPatchesKeepsWOnASphereAndFairsAQuadratic) {
  const TriangleMesh cut = SphereWithCapCut();
  FillOptions options = QuietOptions();
  options.choose_by_patches = true;
  const FillResult sphere = FillHoles(cut, BuildTopology(cut), {0}, options);
  ASSERT_GE(sphere.choice.chosen, 0);
  EXPECT_FALSE(sphere.filled_by_fair);
  EXPECT_GT(sphere.choice.candidates[sphere.choice.chosen].scale, 0);

  const int n = 61;
  const double spacing = 0.05;
  auto height = [](double x, double y) {
    return 0.3 * x * x - 0.2 * y * y + 0.1 * x * y;
  };
  TriangleMesh grid;
  grid.positions.resize(3, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i - n / 2) * spacing, y = (j - n / 2) * spacing;
      grid.positions.col(i * n + j) << x, y, height(x, y);
    }
  }
  grid.triangles.resize(3, 2 * (n - 1) * (n - 1));
  std::vector<char> remove;
  for (int i = 0, t = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + n, c = a + n + 1, d = a + 1;
      grid.triangles.col(t++) << a, b, c;
      grid.triangles.col(t++) << a, c, d;
      for (int k = 0; k < 2; ++k) {
        bool inside = true;
        for (int v : {a, c, k == 0 ? b : d})
          inside &= grid.positions.col(v).head<2>().norm() < 4 * spacing;
        remove.push_back(inside);
      }
    }
  }
  const TriangleMesh holed = RemoveTriangles(grid, remove);
  const MeshTopology topology = BuildTopology(holed);
  // The inner loop: the shorter one (the outer border stays open).
  int hole = 0;
  for (int l = 1; l < topology.num_boundary_loops(); ++l) {
    if (topology.boundary_loops[l].size() <
        topology.boundary_loops[hole].size())
      hole = l;
  }
  options.energy.boundary = BoundaryMode::kFixed;
  const FillResult chosen = FillHoles(holed, topology, {hole}, options);
  options.choose_by_patches = false;
  const FillResult willmore = FillHoles(holed, topology, {hole}, options);
  ASSERT_GE(chosen.choice.chosen, 0);
  EXPECT_TRUE(chosen.filled_by_fair);
  EXPECT_EQ(chosen.choice.candidates[chosen.choice.chosen].start_weights,
            LaplacianWeights::kCotangent);
  auto off_the_field = [&](const FillResult& fill) {
    double sum = 0;
    int count = 0;
    for (size_t v = 0; v < fill.new_vertex.size(); ++v) {
      if (!fill.new_vertex[v]) continue;
      const Eigen::Vector3d p = fill.mesh.positions.col(v);
      sum += std::abs(p.z() - height(p.x(), p.y()));
      ++count;
    }
    return sum / count;
  };
  ASSERT_GT(chosen.patches[0].new_vertices.size(), 3u);
  EXPECT_LT(off_the_field(chosen), off_the_field(willmore));
  // The first test chose the fair and no second test ran, so the density
  // test runs only for a small patch (FillOptions::denser_fair_patch_size).
  EXPECT_EQ(chosen.cut_hole_choice.num_patches, 0);
  ASSERT_LE(chosen.choice.patch_size, FillOptions().denser_fair_patch_size);
  EXPECT_GT(chosen.density_choice.num_patches, 0);
  options.choose_by_patches = true;
  options.denser_fair_patch_size = chosen.choice.patch_size - 1;
  const FillResult large = FillHoles(holed, topology, {hole}, options);
  EXPECT_TRUE(large.filled_by_fair);
  EXPECT_EQ(large.density_choice.num_patches, 0);
}

// FillOptions::cut_hole_patches.  On the curvature-line grid of a torus W
// rebuilds the mesh's own triangles almost exactly, so the known patches
// keep W; the holes' triangles are Liepa's, and on known holes cut nearby
// and filled as the hole is, the cotan fair comes closer.  It does on the
// hole too: measured against the exact torus.
TEST(FillHolesTest, KnownHolesCutNearbyOverruleTheMeshsOwnTriangles) {
  // torus.obj's proportions and grid (../shared/meshes).
  const double R = 1, r = 0.25;
  const TriangleMesh torus = TorusOfRevolution(R, r, 48, 80);
  // The triangles at the vertices within two rings of vertex 0, as
  // tools/cut_holes.py --rings=2 cuts them.
  const std::vector<std::vector<int>> neighbours =
      VertexNeighbours(torus.triangles, torus.num_vertices());
  std::vector<char> in_hole(torus.num_vertices(), 0);
  in_hole[0] = 1;
  for (int ring = 0; ring < 2; ++ring) {
    std::vector<char> next = in_hole;
    for (int v = 0; v < torus.num_vertices(); ++v) {
      if (!in_hole[v]) continue;
      for (int w : neighbours[v]) next[w] = 1;
    }
    in_hole = next;
  }
  std::vector<char> remove(torus.num_triangles(), 0);
  for (int t = 0; t < torus.num_triangles(); ++t) {
    for (int c = 0; c < 3; ++c) remove[t] |= in_hole[torus.triangles(c, t)];
  }
  const TriangleMesh cut = RemoveTriangles(torus, remove);
  const MeshTopology topology = BuildTopology(cut);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  FillOptions options = QuietOptions();
  options.choose_by_patches = true;
  options.cut_hole_patches = 0;
  const FillResult first_test = FillHoles(cut, topology, {0}, options);
  options.cut_hole_patches = 4;
  const FillResult both_tests = FillHoles(cut, topology, {0}, options);
  ASSERT_GE(first_test.choice.chosen, 0);
  EXPECT_FALSE(first_test.filled_by_fair);
  EXPECT_EQ(first_test.cut_hole_choice.num_patches, 0);
  EXPECT_EQ(both_tests.cut_hole_choice.num_patches, 4);
  EXPECT_TRUE(both_tests.filled_by_fair);
  EXPECT_LT(both_tests.cut_hole_choice.candidates[1].patch_error,
            both_tests.cut_hole_choice.candidates[0].patch_error);
  // The torus of revolution about z: its distance in closed form.
  auto off_the_torus = [&](const FillResult& fill) {
    double sum = 0;
    int count = 0;
    for (size_t v = 0; v < fill.new_vertex.size(); ++v) {
      if (!fill.new_vertex[v]) continue;
      const Eigen::Vector3d p = fill.mesh.positions.col(v);
      sum += std::abs(std::hypot(p.head<2>().norm() - R, p.z()) - r);
      ++count;
    }
    return sum / count;
  };
  ASSERT_GT(both_tests.patches[0].new_vertices.size(), 3u);
  EXPECT_LT(off_the_torus(both_tests), 0.8 * off_the_torus(first_test));
  RecordProperty("first_test", std::to_string(off_the_torus(first_test)));
  RecordProperty("both_tests", std::to_string(off_the_torus(both_tests)));
}

// FillOptions::denser_density.  The sphere cap keeps W by both tests, so
// the density test runs on the same known holes: Liepa's sqrt 2 leaves the
// patch coarser than the sphere around it, and at sqrt 3 its chords sag
// less, which the known holes see.  Measured against the exact sphere at
// the added triangles' corners and centroids, the denser fill is closer.
// With a margin no fill can meet, the test changes nothing.
TEST(FillHolesTest, PatchesAreRefinedDenserWhereKnownHolesComeCloser) {
  const TriangleMesh cut = SphereWithCapCut();
  const MeshTopology topology = BuildTopology(cut);
  FillOptions options = QuietOptions();
  options.choose_by_patches = true;
  const FillResult dense = FillHoles(cut, topology, {0}, options);
  options.denser_density = 0;
  const FillResult sparse = FillHoles(cut, topology, {0}, options);
  ASSERT_FALSE(dense.filled_by_fair);
  ASSERT_EQ(dense.density_choice.num_patches, 4);
  EXPECT_LT(dense.density_choice.candidates[1].patch_error,
            FillOptions().denser_margin *
                dense.density_choice.candidates[0].patch_error);
  EXPECT_TRUE(dense.refined_denser);
  EXPECT_FALSE(sparse.refined_denser);
  EXPECT_EQ(sparse.density_choice.num_patches, 0);
  EXPECT_GT(dense.mesh.num_vertices(), sparse.mesh.num_vertices());
  auto off_the_sphere = [&](const FillResult& fill) {
    return TriangleDistances(
               fill.mesh, AddedTriangles(fill.mesh, cut),
               [](const Eigen::Vector3d& p) { return std::abs(p.norm() - 1); })
        .mean;
  };
  EXPECT_LT(off_the_sphere(dense), 0.8 * off_the_sphere(sparse));
  RecordProperty("dense", std::to_string(off_the_sphere(dense)));
  RecordProperty("sparse", std::to_string(off_the_sphere(sparse)));
  options.denser_density = FillOptions().denser_density;
  options.denser_margin = 1e-3;
  const FillResult declined = FillHoles(cut, topology, {0}, options);
  EXPECT_EQ(declined.density_choice.num_patches, 4);
  EXPECT_FALSE(declined.refined_denser);
  EXPECT_EQ(declined.mesh.positions, sparse.mesh.positions);
  EXPECT_EQ(declined.mesh.triangles, sparse.mesh.triangles);
}

// Fairing along the normals from the bi-Laplace start: the same cap comes
// at least twofold closer to the sphere than the start, the solve ends on
// its tolerance, and no patch triangle degenerates.
TEST(FillHolesTest, FairingAlongTheNormalsConvergesCloseToTheSphere) {
  const TriangleMesh cut = SphereWithCapCut();
  const MeshTopology topology = BuildTopology(cut);
  FillOptions options = QuietOptions();
  options.fair = false;
  const FillResult start = FillHoles(cut, topology, {0}, options);
  options.fair = true;
  options.along_normals = true;
  const FillResult fair = FillHoles(cut, topology, {0}, options);
  EXPECT_EQ(fair.fairing.termination, Termination::kConvergence)
      << fair.fairing.message;
  const TriangleMesh truth = Icosphere(6);  // SurfaceDistance keeps a reference
  const SurfaceDistance distance(truth);
  const DistanceStatistics start_distance =
      TriangleDistances(start.mesh, AddedTriangles(start.mesh, cut), distance);
  const DistanceStatistics fair_distance =
      TriangleDistances(fair.mesh, AddedTriangles(fair.mesh, cut), distance);
  EXPECT_LT(fair_distance.mean, 0.5 * start_distance.mean);
  // Over the patch's triangles alone.
  const std::vector<int> added = AddedTriangles(fair.mesh, cut);
  Eigen::Matrix3Xi patch(3, added.size());
  for (size_t k = 0; k < added.size(); ++k)
    patch.col(k) = fair.mesh.triangles.col(added[k]);
  const double smallest = SmallestTriangleAngle(fair.mesh.positions, patch);
  EXPECT_GT(smallest * 180 / M_PI, 15);
}

// A hole cut through a vertex (two disks of the unit sphere touching at
// one point, whose copies the loop passes): welded, the fill is two disks
// meeting at one vertex again, closer to the sphere than the patch that must
// bridge the pinch without a chord between the copies (its farthest point
// at least three times closer), with a third of its dihedral jump.
TEST(FillHolesTest, HoleCutThroughAVertexIsFilledAsTheTwoDisksItBounds) {
  int kept = -1, copy = -1;
  const TriangleMesh cut = testing::SphereWithBowtieHole(4, 0.15, &kept, &copy);
  const MeshTopology topology = BuildTopology(cut);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  ASSERT_GE(copy, 0);
  FillOptions options = QuietOptions();
  const FillResult welded = FillHoles(cut, topology, {0}, options);
  options.weld_pinches = false;
  const FillResult bridged = FillHoles(cut, topology, {0}, options);
  ASSERT_EQ(welded.patches[0].welded.size(), 1u);
  EXPECT_EQ(welded.output_index[copy], welded.output_index[kept]);
  EXPECT_EQ(welded.mesh.num_vertices(),
            cut.num_vertices() - 1 +
                static_cast<int>(welded.patches[0].new_vertices.size()));
  EXPECT_NO_THROW(Validate(welded.mesh));
  EXPECT_NO_THROW(Validate(bridged.mesh));
  auto sphere_distance = [](const Eigen::Vector3d& p) {
    return std::abs(p.norm() - 1);
  };
  const DistanceStatistics welded_distance = TriangleDistances(
      welded.mesh, AddedTriangles(welded.mesh, cut), sphere_distance);
  const DistanceStatistics bridged_distance = TriangleDistances(
      bridged.mesh, AddedTriangles(bridged.mesh, cut), sphere_distance);
  // Measured: mean 2.8e-4 against 3.8e-4, largest 1.9e-3 against 9.2e-3.
  EXPECT_LT(welded_distance.mean, bridged_distance.mean);
  EXPECT_LT(welded_distance.max, bridged_distance.max / 3);
  const double welded_jump =
      LargestDihedralJump(topology, 0, welded.mesh, BuildTopology(welded.mesh),
                          welded.output_index);
  const double bridged_jump = LargestDihedralJump(topology, 0, bridged.mesh,
                                                  BuildTopology(bridged.mesh));
  EXPECT_LT(welded_jump, bridged_jump / 3);  // 0.020 against 0.14 rad
  RecordProperty("welded_mean", std::to_string(welded_distance.mean));
  RecordProperty("bridged_mean", std::to_string(bridged_distance.mean));
  RecordProperty("welded_jump", std::to_string(welded_jump));
  RecordProperty("bridged_jump", std::to_string(bridged_jump));
}

// A hole of two rings cut around vertex 873 of the elephant: over free
// positions W thins a patch triangle from 19 degrees in the start to 0.23
// without any edge reaching the collapse guard.  By default the converged
// patch is relaxed tangentially: every triangle at a new vertex keeps half
// the start's smallest angle, and the patch stays far closer to the truth
// than its bi-Laplace start (measured: 0.11 h against 0.55 h mean).
TEST(FillHolesTest, TrianglesThatWThinsWithoutACollapseAreRelaxed) {
  const TriangleMesh truth =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/elephant.off");
  const int n = truth.num_vertices();
  const std::vector<std::vector<int>> ring =
      VertexNeighbours(truth.triangles, n);
  std::vector<char> cut_vertex(n, 0);
  cut_vertex[873] = 1;
  for (int rings = 0; rings < 2; ++rings) {
    std::vector<char> next = cut_vertex;
    for (int v = 0; v < n; ++v)
      if (cut_vertex[v])
        for (int w : ring[v]) next[w] = 1;
    cut_vertex = next;
  }
  std::vector<char> remove(truth.num_triangles(), 0);
  for (int t = 0; t < truth.num_triangles(); ++t)
    for (int c = 0; c < 3; ++c) remove[t] |= cut_vertex[truth.triangles(c, t)];
  const TriangleMesh cut = RemoveTriangles(truth, remove);
  const MeshTopology topology = BuildTopology(cut);
  ASSERT_EQ(topology.num_boundary_loops(), 1);

  auto smallest_new_angle = [](const FillResult& result) {
    std::vector<char> fixed(result.new_vertex.size());
    for (size_t v = 0; v < fixed.size(); ++v) fixed[v] = !result.new_vertex[v];
    return SmallestTriangleAngle(result.mesh.positions, result.mesh.triangles,
                                 fixed);
  };
  const SurfaceDistance to_truth(truth);
  auto mean_distance = [&](const FillResult& result) {
    return TriangleDistances(
               result.mesh, AddedTriangles(result.mesh, cut),
               [&](const Eigen::Vector3d& p) { return to_truth(p); })
        .mean;
  };
  FillOptions options;
  options.choose_by_patches = false;  // W's fairing itself
  options.fair = false;
  const FillResult start = FillHoles(cut, topology, {0}, options);
  options.fair = true;
  options.relax_rounds = 0;
  options.fall_back_along_normals = false;
  const FillResult thinned = FillHoles(cut, topology, {0}, options);
  EXPECT_EQ(thinned.fairing.termination, Termination::kConvergence);
  EXPECT_LT(smallest_new_angle(thinned), 0.1 * smallest_new_angle(start));
  options.relax_rounds = FillOptions().relax_rounds;
  options.fall_back_along_normals = true;
  const FillResult relaxed = FillHoles(cut, topology, {0}, options);
  EXPECT_TRUE(relaxed.relaxed_tangentially);
  EXPECT_FALSE(relaxed.fell_back_along_normals);
  EXPECT_GE(smallest_new_angle(relaxed),
            kSoundAngleFraction * smallest_new_angle(start));
  EXPECT_LT(mean_distance(relaxed), 0.5 * mean_distance(start));
  EXPECT_NO_THROW(Validate(relaxed.mesh));
  RecordProperty("start_mean", std::to_string(mean_distance(start)));
  RecordProperty("thinned_mean", std::to_string(mean_distance(thinned)));
  RecordProperty("relaxed_mean", std::to_string(mean_distance(relaxed)));
}

// The outer border of an open surface against a hole in a closed one.
TEST(FindOuterBorderTest, BordersSpanTheSurfaceHolesDoNot) {
  // A spherical patch with a hole: its outer border spans almost all of it.
  const TriangleMesh patch = SphericalHexagon(12, 5, 1.2);
  const MeshTopology patch_topology = BuildTopology(patch);
  double spanned = 0;
  const int border = FindOuterBorder(patch, patch_topology, 0.4, &spanned);
  ASSERT_GE(border, 0);
  EXPECT_EQ(patch_topology.boundary_loops[border].size(), 72u);
  EXPECT_GT(spanned, 0.9);
  // A cap z > 0.6 cut from the unit sphere: the hole spans 0.64 pi of the
  // remaining 4 pi - 0.8 pi, about 0.2.
  const TriangleMesh sphere = Icosphere(3);
  std::vector<char> remove(sphere.num_triangles(), 0);
  for (int f = 0; f < sphere.num_triangles(); ++f) {
    bool above = true;
    for (int c = 0; c < 3; ++c)
      above = above && sphere.positions(2, sphere.triangles(c, f)) > 0.6;
    remove[f] = above;
  }
  const TriangleMesh holed = RemoveTriangles(sphere, remove);
  const MeshTopology holed_topology = BuildTopology(holed);
  ASSERT_EQ(holed_topology.num_boundary_loops(), 1);
  EXPECT_EQ(FindOuterBorder(holed, holed_topology, 0.4, &spanned), -1);
  EXPECT_NEAR(spanned, 0.64 / 3.2, 0.05);
  // A closed mesh has none.
  EXPECT_EQ(FindOuterBorder(sphere, BuildTopology(sphere)), -1);
}

}  // namespace
}  // namespace willmore
