// Restoration and denoising: selections, G1 restoration of a noisy patch,
// and Willmore flow that smooths without shrinking.
#include "willmore/restoration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "test_util.h"
#include "willmore/classical_smoothing.h"
#include "willmore/errors.h"
#include "willmore/flow.h"
#include "willmore/mean_curvature_flow.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/minimizer.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"
#include "willmore/vertex_selection.h"

namespace willmore {
namespace {

TEST(VertexSelectionTest, FilesUseTheMeshFilesNumbers) {
  const std::string folder = testing::MakeTemporaryFolder();
  // Vertex 0 is unreferenced: it is dropped, and file vertex 2 becomes 1.
  testing::WriteText(
      folder + "/m.off",
      "OFF\n5 2 0\n9 9 9\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 1 2 3\n3 1 3 4\n");
  const TriangleMesh mesh = ReadMesh(folder + "/m.off");
  ASSERT_EQ(mesh.num_vertices(), 4);
  testing::WriteText(folder + "/v.txt", "# free\n2\n\n4\n");
  EXPECT_EQ(FreeVerticesFromFile(folder + "/v.txt", mesh),
            (std::vector<char>{0, 1, 0, 1}));
  testing::WriteText(folder + "/f.txt", "1\n");
  EXPECT_EQ(FreeFaceVerticesFromFile(folder + "/f.txt", mesh),
            (std::vector<char>{1, 0, 1, 1}));
  for (const auto& [contents, expected] :
       {std::pair{"7\n", "line 1: vertex 7 is out of range"},
        std::pair{"0\n", "line 1: vertex 0 is not used by any face"},
        std::pair{"1\nx\n", "line 2: expected one non-negative index"},
        std::pair{"-1\n", "line 1: expected one non-negative index"}}) {
    testing::WriteText(folder + "/bad.txt", contents);
    try {
      FreeVerticesFromFile(folder + "/bad.txt", mesh);
      ADD_FAILURE() << contents;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << error.what();
      EXPECT_EQ(std::string(error.what()).rfind(folder + "/bad.txt: ", 0), 0u);
    }
  }
  EXPECT_EQ(FreeVerticesInSphere(mesh, Eigen::Vector3d(0, 0, 0), 0.5),
            (std::vector<char>{1, 0, 0, 0}));
  EXPECT_THROW(FreeVerticesFromProperty(mesh, "mask"), InputError);
}

// Distance to the unit sphere, the true surface.  (Vertex-to-vertex
// distances would not do: W depends on circles only, so vertices may slide
// along the surface at no cost.)
double MaxDistanceToUnitSphere(const Eigen::Matrix3Xd& x) {
  return (x.colwise().norm().array() - 1).abs().maxCoeff();
}

// Noise on a patch of a round sphere, restored with everything else held:
// the patch goes back towards the sphere, its W falls, the rest stays.
// The icosahedron has 30 edges of one length, 4 / sqrt(10 + 2 sqrt 5) on the
// unit sphere; moving one vertex to the centre shortens its five edges to 1
// and leaves the other 25, so the median stays.
// The smallest angle against closed forms: the icosahedron's triangles are
// equilateral (pi / 3); a 2 x 1 rectangle cut by a diagonal has atan(1/2);
// with every vertex held nothing is measured (pi).
TEST(MeshMeasuresTest, SmallestTriangleAngle) {
  const TriangleMesh ico = Icosahedron();
  EXPECT_NEAR(SmallestTriangleAngle(ico.positions, ico.triangles), M_PI / 3,
              1e-12);
  TriangleMesh square;
  square.positions.resize(3, 4);
  square.positions << 0, 2, 2, 0,  //
      0, 0, 1, 1,                  //
      0, 0, 0, 0;
  square.triangles.resize(3, 2);
  square.triangles << 0, 0, 1, 2, 2, 3;
  // Both triangles are right triangles with legs 2 and 1: atan(1 / 2).
  EXPECT_NEAR(SmallestTriangleAngle(square.positions, square.triangles),
              std::atan(0.5), 1e-12);
  EXPECT_EQ(
      SmallestTriangleAngle(square.positions, square.triangles, {1, 1, 1, 1}),
      M_PI);
}

TEST(MeshMeasuresTest, EdgeLengthSummary) {
  TriangleMesh mesh = Icosahedron();
  const double edge = 4 / std::sqrt(10 + 2 * std::sqrt(5.0));
  EdgeLengthSummary summary =
      SummarizeEdgeLengths(mesh.positions, mesh.triangles);
  EXPECT_NEAR(summary.shortest, edge, 1e-12);
  EXPECT_NEAR(summary.median, edge, 1e-12);
  mesh.positions.col(0) *= 0;
  summary = SummarizeEdgeLengths(mesh.positions, mesh.triangles);
  EXPECT_NEAR(summary.shortest, 1, 1e-12);
  EXPECT_NEAR(summary.median, edge, 1e-12);
  EXPECT_EQ(
      SummarizeEdgeLengths(mesh.positions, Eigen::Matrix3Xi(3, 0)).shortest, 0);
}

TEST(RestorationTest, NoisyPatchOfASphereIsRestored) {
  const TriangleMesh truth = Icosphere(3);
  const Eigen::Vector3d centre(0, 0, 1);
  const std::vector<char> free = FreeVerticesInSphere(truth, centre, 0.5);
  TriangleMesh noisy = truth;
  TriangleMesh noise = truth;
  noise.positions.setZero();
  PerturbVertices(0.02, 7, &noise);
  int num_free = 0;
  for (int v = 0; v < truth.num_vertices(); ++v) {
    if (free[v]) {
      noisy.positions.col(v) += noise.positions.col(v);
      ++num_free;
    }
  }
  ASSERT_GT(num_free, 20);
  std::vector<char> fixed(free.size());
  for (size_t v = 0; v < free.size(); ++v) fixed[v] = !free[v];
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  SolverOptions options;
  options.solver = SolverKind::kDogleg;
  StoppingRules rules;
  rules.max_iterations = 100;
  Eigen::Matrix3Xd x = noisy.positions;
  const SolveSummary summary = Minimize(energy, fixed, options, rules, &x);
  EXPECT_LT(summary.final_W, 1e-3 * summary.initial_W);
  const double before = MaxDistanceToUnitSphere(noisy.positions);
  const double after = MaxDistanceToUnitSphere(x);
  EXPECT_LT(after, 0.1 * before) << before << " -> " << after;
  for (int v = 0; v < truth.num_vertices(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(x.col(v), noisy.positions.col(v));
    }
  }
}

// 100 adaptive denoising steps from dt = 1e-4 on a noisy icosphere.
SolveSummary DenoiseNoisySphere(Integrator integrator,
                                const TriangleMesh& sphere, Eigen::Matrix3Xd* x,
                                int held_vertex = -1) {
  const WillmoreEnergy energy(BuildTopology(sphere), EnergyOptions());
  FlowOptions flow;
  flow.integrator = integrator;
  flow.dt = 1e-4;
  flow.adaptive_dt = true;
  StoppingRules rules;
  rules.max_iterations = 100;
  *x = sphere.positions;
  std::vector<char> fixed(sphere.num_vertices(), 0);
  if (held_vertex >= 0) fixed[held_vertex] = 1;
  return Flow(energy, fixed, flow, rules, x);
}

// Denoising a noisy sphere: W falls by far more than 90% and the volume
// stays within 1%; implicit mean-curvature flow removing the same noise
// (cotan Laplacian, backward Euler) shrinks it.
TEST(DenoisingTest, WillmoreFlowDoesNotShrink) {
  const TriangleMesh sphere = NoisyIcosphere(4, 0.01, 3);
  const WillmoreEnergy energy(BuildTopology(sphere), EnergyOptions());
  Eigen::Matrix3Xd x;
  const SolveSummary summary =
      DenoiseNoisySphere(Integrator::kSemiImplicit, sphere, &x);
  EXPECT_LT(summary.final_W, 0.1 * summary.initial_W);
  const double volume = EnclosedVolume(sphere.positions, sphere.triangles);
  const double willmore_change = EnclosedVolume(x, sphere.triangles) - volume;
  EXPECT_LT(std::abs(willmore_change), 0.01 * volume);
  // Mean-curvature flow until it has removed as much of the noise: W down
  // to Willmore flow's final W or to 1% of the start, whichever is larger.
  const double target = std::max(summary.final_W, 0.01 * summary.initial_W);
  Eigen::Matrix3Xd y = sphere.positions;
  int steps = 0;
  while (energy.Evaluate(y) > target && steps < 1000) {
    ASSERT_TRUE(ImplicitMeanCurvatureStep(sphere.triangles, 1e-4, {}, &y));
    ++steps;
  }
  ASSERT_LE(energy.Evaluate(y), target);
  const double mcf_change = EnclosedVolume(y, sphere.triangles) - volume;
  EXPECT_LT(mcf_change, -0.01 * volume);
  EXPECT_GT(std::abs(mcf_change), 5 * std::abs(willmore_change));
  RecordProperty("willmore_volume_change",
                 std::to_string(willmore_change / volume));
  RecordProperty("mcf_volume_change", std::to_string(mcf_change / volume));
  RecordProperty("mcf_steps", std::to_string(steps));
  RecordProperty("W", std::to_string(summary.initial_W) + " -> " +
                          std::to_string(summary.final_W) + " / mcf " +
                          std::to_string(energy.Evaluate(y)));
}

// The preconditioned gradient flow (denoise's former default).  With
// nothing held it gives the result back the input's centroid and size
// (W is similarity-invariant), which would hide a shrinking flow; so the
// shrinkage is measured with one vertex held, where no such correction
// runs, while W falls by 90%; W never rises over an accepted step.
TEST(DenoisingTest, PreconditionedGradientFlowDoesNotShrink) {
  const TriangleMesh sphere = NoisyIcosphere(4, 0.01, 3);
  const double volume = EnclosedVolume(sphere.positions, sphere.triangles);
  Eigen::Matrix3Xd x;
  const SolveSummary summary = DenoiseNoisySphere(
      Integrator::kPreconditionedGradient, sphere, &x, /*held_vertex=*/0);
  EXPECT_LT(summary.final_W, 0.1 * summary.initial_W);
  // It does not shrink (implicit mean-curvature flow removing this noise
  // loses more than 1%, DenoisingTest.WillmoreFlowDoesNotShrink); it grows
  // by 2.1%: W is scale-invariant, and the flow drifts along that null
  // direction about the held vertex.
  const double change = EnclosedVolume(x, sphere.triangles) / volume - 1;
  EXPECT_GT(change, -0.005);
  EXPECT_LT(change, 0.05);
  EXPECT_EQ(x.col(0), sphere.positions.col(0));
  double W = summary.trace.front().W;
  for (const IterationRecord& r : summary.trace) {
    if (!r.accepted) continue;
    EXPECT_LE(r.W, W * (1 + 1e-12)) << r.iteration;
    W = r.W;
  }
  // With nothing held the correction keeps the centroid.
  Eigen::Matrix3Xd y;
  DenoiseNoisySphere(Integrator::kPreconditionedGradient, sphere, &y);
  EXPECT_LT((y.rowwise().mean() - sphere.positions.rowwise().mean()).norm(),
            1e-12);
}

// The cotan Laplacian of a linear function vanishes at interior vertices,
// and implicit mean-curvature flow shrinks a round sphere at the rate of
// the smooth flow: r' = -2 / r, so r(t)^2 = r0^2 - 4 t.
TEST(MeanCurvatureFlowTest, ShrinksASphereAtTheSmoothRate) {
  const TriangleMesh sphere = Icosphere(4);
  const Eigen::SparseMatrix<double> L =
      CotanLaplacian(sphere.positions, sphere.triangles);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(sphere.num_vertices());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::Matrix3Xd x = sphere.positions;
  const double dt = 1e-3;
  for (int step = 0; step < 50; ++step)
    ASSERT_TRUE(ImplicitMeanCurvatureStep(sphere.triangles, dt, {}, &x));
  const double radius = x.colwise().norm().mean();
  EXPECT_NEAR(radius, std::sqrt(1 - 4 * 50 * dt), 0.01);
}

// The smallest triangle angle at the free vertices, in degrees.
double SmallestFreeAngle(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t,
                         const std::vector<char>& fixed) {
  return SmallestTriangleAngle(x, t, fixed) * 180 / M_PI;
}

// A part of the free region with no held vertex around it: counted, and
// refused by the restoration, whose fair would put it at the origin.
TEST(RestoreAlongNormalsTest, RegionsWithoutHeldSurroundingsAreRefused) {
  const TriangleMesh sphere = Icosphere(2);
  const int n = sphere.num_vertices();
  std::vector<char> fixed(n, 0);
  EXPECT_EQ(FreeVerticesWithoutHeldSurroundings(sphere.triangles, fixed), n);
  fixed[0] = 1;
  EXPECT_EQ(FreeVerticesWithoutHeldSurroundings(sphere.triangles, fixed), 0);
  // A held band |z| < 0.3 splits the free vertices into two caps, each
  // next to it.
  std::fill(fixed.begin(), fixed.end(), 0);
  for (int v = 0; v < n; ++v) fixed[v] = std::abs(sphere.positions(2, v)) < 0.3;
  EXPECT_EQ(FreeVerticesWithoutHeldSurroundings(sphere.triangles, fixed), 0);
  // Two meshes side by side, the second with nothing held.
  TriangleMesh both = sphere;
  both.positions.conservativeResize(3, 2 * n);
  both.positions.rightCols(n) =
      sphere.positions.colwise() + Eigen::Vector3d(5, 0, 0);
  both.triangles.conservativeResize(3, 2 * sphere.num_triangles());
  both.triangles.rightCols(sphere.num_triangles()) =
      sphere.triangles.array() + n;
  std::vector<char> first_held(2 * n, 0);
  first_held[0] = 1;
  EXPECT_EQ(FreeVerticesWithoutHeldSurroundings(both.triangles, first_held), n);
  const MeshTopology topology = BuildTopology(both);
  const WillmoreEnergy energy(topology, EnergyOptions());
  Eigen::Matrix3Xd x = both.positions;
  EXPECT_THROW(RestoreAlongNormals(both, energy, EnergyOptions(), first_held,
                                   RestorationOptions(), StoppingRules(), &x),
               OptionsError);
  EXPECT_EQ(x, both.positions);
}

// A cap z > 0.6 of the unit icosphere, pushed out by a bump, is restored to
// the sphere (the round sphere is a Willmore surface): every free vertex
// ends within 2% of an edge of it, the triangles stay sound, and the
// solve converges over the cap's region alone.
TEST(RestoreAlongNormalsTest, SphereCapComesBackToTheSphere) {
  TriangleMesh sphere = Icosphere(4);
  const double h =
      SummarizeEdgeLengths(sphere.positions, sphere.triangles).median;
  std::vector<char> fixed(sphere.num_vertices(), 1);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const double z = sphere.positions(2, v);
    if (z > 0.6) {
      fixed[v] = 0;
      sphere.positions.col(v) *= 1 + 0.2 * (z - 0.6);  // the bump
    }
  }
  const MeshTopology topology = BuildTopology(sphere);
  const WillmoreEnergy energy(topology, EnergyOptions());
  Eigen::Matrix3Xd x = sphere.positions;
  const SolveSummary summary =
      RestoreAlongNormals(sphere, energy, EnergyOptions(), fixed,
                          RestorationOptions(), StoppingRules(), &x);
  EXPECT_EQ(summary.termination, Termination::kConvergence) << summary.message;
  double largest = 0, damaged = 0;
  for (int v = 0; v < x.cols(); ++v) {
    if (fixed[v]) continue;
    largest = std::max(largest, std::abs(x.col(v).norm() - 1));
    damaged = std::max(damaged, std::abs(sphere.positions.col(v).norm() - 1));
  }
  EXPECT_LT(largest, 0.02 * h) << "damage was " << damaged / h << " h";
  EXPECT_GT(SmallestFreeAngle(x, sphere.triangles, fixed), 30);
  EXPECT_LT(summary.final_W, summary.initial_W);
  EXPECT_NEAR(summary.final_W, energy.Evaluate(x), 1e-9 * summary.final_W);
}

// The mean distance of the free vertices (fixed[v] == 0) to the truth.
double MeanFreeDistance(const SurfaceDistance& distance,
                        const Eigen::Matrix3Xd& x,
                        const std::vector<char>& fixed) {
  double sum = 0;
  int count = 0;
  for (int v = 0; v < x.cols(); ++v) {
    if (fixed[v]) continue;
    sum += distance(x.col(v));
    ++count;
  }
  return sum / count;
}

// A noisy patch of Spot (0.1 h along the normals, 7% of the diagonal
// around vertex 1000): the default restoration (chosen on known patches) is
// closer to the clean surface than both bi-Laplacian fairs of the region,
// with no edge collapse and the smallest angle at least half the input's.
TEST(RestoreAlongNormalsTest, NoisyPatchCloserThanTheBiLaplacianFair) {
  const TriangleMesh truth =
      ReadMesh(std::string(WILLMORE_DATA_DIR) + "/spot.obj");
  const MeshTopology topology = BuildTopology(truth);
  const double h =
      SummarizeEdgeLengths(truth.positions, truth.triangles).median;
  const Eigen::Vector3d centre = truth.positions.col(1000);
  const double radius = 0.07 * BoundingBoxDiagonal(truth.positions);
  std::vector<char> fixed(truth.num_vertices(), 1);
  TriangleMesh noisy = truth;
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian(0, 0.1 * h);
  int num_free = 0;
  for (int v = 0; v < truth.num_vertices(); ++v) {
    if ((truth.positions.col(v) - centre).norm() > radius) continue;
    fixed[v] = 0;
    ++num_free;
    noisy.positions.col(v) +=
        gaussian(random) * noisy.positions.col(v).normalized();
  }
  ASSERT_GT(num_free, 20);
  const SurfaceDistance distance(truth);
  auto mean_distance = [&](const Eigen::Matrix3Xd& x) {
    return MeanFreeDistance(distance, x, fixed);
  };
  const WillmoreEnergy energy(topology, EnergyOptions());
  Eigen::Matrix3Xd x = noisy.positions;
  const SolveSummary summary =
      RestoreAlongNormals(noisy, energy, EnergyOptions(), fixed,
                          RestorationOptions(), StoppingRules(), &x);
  EXPECT_NE(summary.termination, Termination::kEdgeCollapse);
  const double restored = mean_distance(x);
  for (const auto weights :
       {LaplacianWeights::kCotangent, LaplacianWeights::kUniform}) {
    Eigen::Matrix3Xd y = noisy.positions;
    ASSERT_TRUE(BiLaplacianFair(truth.triangles, fixed, weights, &y));
    EXPECT_LT(restored, mean_distance(y));
  }
  EXPECT_GE(SmallestFreeAngle(x, truth.triangles, fixed),
            0.5 * SmallestFreeAngle(noisy.positions, truth.triangles, fixed));
}

// The elephant with a free sphere of 5% of its diagonal around a vertex, as
// restoration_benchmark --cases=patches frees it.
struct ElephantRegion {
  explicit ElephantRegion(int centre_vertex, double relative_size = 0.05)
      : truth(ReadMesh(std::string(WILLMORE_DATA_DIR) + "/elephant.off")),
        topology(BuildTopology(truth)),
        h(SummarizeEdgeLengths(truth.positions, truth.triangles).median),
        normals(VertexNormals(truth.positions, truth.triangles)),
        fixed(truth.num_vertices(), 1),
        relative_radius(truth.num_vertices()) {
    const Eigen::Vector3d centre = truth.positions.col(centre_vertex);
    const double radius = relative_size * BoundingBoxDiagonal(truth.positions);
    for (int v = 0; v < truth.num_vertices(); ++v) {
      relative_radius[v] = (truth.positions.col(v) - centre).norm() / radius;
      if (relative_radius[v] <= 1) {
        fixed[v] = 0;
        ++num_free;
      }
    }
  }
  // The free vertices moved along their normals by noise of `sigma` h
  // (seed 3, in the order of the vertices, as restoration_benchmark does).
  TriangleMesh Noisy(double sigma) const {
    TriangleMesh noisy = truth;
    std::mt19937 random(3);
    std::normal_distribution<double> gaussian(0, 1);
    for (int v = 0; v < noisy.num_vertices(); ++v) {
      if (fixed[v]) continue;
      noisy.positions.col(v) += sigma * h * gaussian(random) * normals.col(v);
    }
    return noisy;
  }
  const TriangleMesh truth;
  const MeshTopology topology;
  const double h;
  const Eigen::Matrix3Xd normals;
  std::vector<char> fixed;
  std::vector<double> relative_radius;  // distance to the centre / radius
  int num_free = 0;
};

// A smooth bump of 2 h on a free sphere of 5% of the elephant's diagonal
// (the restoration benchmark's case).  The cotan fair reads its weights at
// the bumped positions, which the known patches cannot show; the flow from
// the uniform fair, whose weights are the connectivity's, is judged on them
// as it fares in the region, and it rebuilds the bump a third closer than
// the cotan fair (0.145 h against 0.219 h, where the five candidates
// without it tied the fair).
TEST(RestoreAlongNormalsTest, BumpOnTheElephantRebuiltCloserThanTheCotanFair) {
  const ElephantRegion region(1200);
  const std::vector<char>& fixed = region.fixed;
  TriangleMesh bumped = region.truth;
  for (int v = 0; v < bumped.num_vertices(); ++v) {
    if (fixed[v]) continue;
    const double r = region.relative_radius[v];
    bumped.positions.col(v) +=
        2 * region.h * std::pow(1 - r * r, 2) * region.normals.col(v);
  }
  ASSERT_GT(region.num_free, 20);
  const SurfaceDistance distance(region.truth);
  auto mean_distance = [&](const Eigen::Matrix3Xd& x) {
    return MeanFreeDistance(distance, x, fixed);
  };
  const WillmoreEnergy energy(region.topology, EnergyOptions());
  Eigen::Matrix3Xd x = bumped.positions;
  RestorationChoice choice;
  const SolveSummary summary =
      RestoreAlongNormals(bumped, energy, EnergyOptions(), fixed,
                          RestorationOptions(), StoppingRules(), &x, &choice);
  EXPECT_EQ(summary.termination, Termination::kConvergence) << summary.message;
  Eigen::Matrix3Xd fair = bumped.positions;
  ASSERT_TRUE(BiLaplacianFair(bumped.triangles, fixed,
                              LaplacianWeights::kCotangent, &fair));
  EXPECT_LT(mean_distance(x), 0.8 * mean_distance(fair));
  ASSERT_GE(choice.chosen, 0);
  EXPECT_EQ(choice.candidates[choice.chosen].start_weights,
            LaplacianWeights::kUniform);
  EXPECT_EQ(choice.candidates[choice.chosen].scale, 1);
}

// A noisy patch of the elephant (a free sphere of 5% of the diagonal around
// vertex 1157, noise of 0.1 h along the normals), a region drawn by
// restoration_benchmark --patch_seed=1: its known patches choose the cotan
// fair, whose weights place the free vertices with a triangle of 10.5
// degrees where the damaged region's smallest is 25.8.  Neither the fair
// nor a flow along the normals evens triangles out, so the restoration
// relaxes them in their tangent planes, above half the input's angle and
// no farther from the truth than the fair.
TEST(RestoreAlongNormalsTest, ThinTrianglesOfTheFairAreRelaxed) {
  const ElephantRegion region(1157);
  const std::vector<char>& fixed = region.fixed;
  const Eigen::Matrix3Xi& triangles = region.truth.triangles;
  const TriangleMesh noisy = region.Noisy(0.1);
  const double input_angle =
      SmallestTriangleAngle(noisy.positions, triangles, fixed);
  const WillmoreEnergy energy(region.topology, EnergyOptions());
  auto restore = [&](int relaxation_steps) {
    RestorationOptions options;
    options.relaxation_steps = relaxation_steps;
    Eigen::Matrix3Xd x = noisy.positions;
    const SolveSummary summary = RestoreAlongNormals(
        noisy, energy, EnergyOptions(), fixed, options, StoppingRules(), &x);
    EXPECT_EQ(summary.termination, Termination::kConvergence);
    return x;
  };
  // Without the relaxation the fair's thin triangle stays.
  const Eigen::Matrix3Xd unrelaxed = restore(0);
  ASSERT_LT(SmallestTriangleAngle(unrelaxed, triangles, fixed),
            kSoundAngleFraction * input_angle);
  const Eigen::Matrix3Xd relaxed =
      restore(RestorationOptions().relaxation_steps);
  EXPECT_GE(SmallestTriangleAngle(relaxed, triangles, fixed),
            kSoundAngleFraction * input_angle);
  const SurfaceDistance distance(region.truth);
  EXPECT_LE(MeanFreeDistance(distance, relaxed, fixed),
            MeanFreeDistance(distance, unrelaxed, fixed));
}

// The elephant with a free sphere of 7% of the diagonal around vertex 2423
// and noise of 0.1 h (restoration_benchmark --patch_seed=8
// --patch_radius=0.07): the known patches choose the uniform fair, which
// leaves a triangle of 10.8 degrees where the damaged region's smallest is
// 28.2, and which the tangential relaxation does not lift (the uniform
// fair's positions are nearly where its own Laplacian puts them).  The
// next candidate that keeps half the input's angle is taken, and here it is
// closer to the truth too.
TEST(RestoreAlongNormalsTest, ACandidateBelowTheFloorGivesWayToTheNext) {
  const ElephantRegion region(2423, 0.07);
  const std::vector<char>& fixed = region.fixed;
  const Eigen::Matrix3Xi& triangles = region.truth.triangles;
  const TriangleMesh noisy = region.Noisy(0.1);
  const double floor = kSoundAngleFraction *
                       SmallestTriangleAngle(noisy.positions, triangles, fixed);
  const WillmoreEnergy energy(region.topology, EnergyOptions());
  RestorationOptions uniform;
  uniform.choose_by_patches = false;
  uniform.start_weights = LaplacianWeights::kUniform;
  uniform.scale = 0;
  Eigen::Matrix3Xd alone = noisy.positions;
  RestoreAlongNormals(noisy, energy, EnergyOptions(), fixed, uniform,
                      StoppingRules(), &alone);
  ASSERT_LT(SmallestTriangleAngle(alone, triangles, fixed), floor);
  Eigen::Matrix3Xd x = noisy.positions;
  RestorationChoice choice;
  const SolveSummary summary =
      RestoreAlongNormals(noisy, energy, EnergyOptions(), fixed,
                          RestorationOptions(), StoppingRules(), &x, &choice);
  EXPECT_EQ(summary.termination, Termination::kConvergence);
  EXPECT_NE(summary.message.find("was taken"), std::string::npos)
      << summary.message;
  ASSERT_GE(choice.chosen, 0);
  EXPECT_FALSE(choice.candidates[choice.chosen].start_weights ==
                   LaplacianWeights::kUniform &&
               choice.candidates[choice.chosen].scale == 0);
  EXPECT_GE(SmallestTriangleAngle(x, triangles, fixed), floor);
  const SurfaceDistance distance(region.truth);
  EXPECT_LT(MeanFreeDistance(distance, x, fixed),
            MeanFreeDistance(distance, alone, fixed));
}

// A quadratic height field on a regular grid (every quad split along the
// same diagonal): the uniform Laplacian of a quadratic is constant there, so
// the uniform bi-Laplacian fair rebuilds any patch of it exactly, and the
// cotan fair and the Willmore patches do not.  The choice on known patches
// must find that, and the restoration of a bumped region must then
// reproduce the field to roundoff.
TEST(ChooseRestorationTest, QuadraticHeightFieldTakesTheUniformFair) {
  const int n = 61;
  const double spacing = 0.05;
  TriangleMesh grid;
  grid.positions.resize(3, n * n);
  auto height = [](double x, double y) {
    return 0.3 * x * x - 0.2 * y * y + 0.1 * x * y + 0.05 * x;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i - n / 2) * spacing, y = (j - n / 2) * spacing;
      grid.positions.col(i * n + j) << x, y, height(x, y);
    }
  }
  grid.triangles.resize(3, 2 * (n - 1) * (n - 1));
  int t = 0;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + n, c = a + n + 1, d = a + 1;
      grid.triangles.col(t++) << a, b, c;
      grid.triangles.col(t++) << a, c, d;
    }
  }
  const Eigen::Matrix3Xd truth = grid.positions;
  std::vector<char> fixed(n * n, 1);
  for (int v = 0; v < n * n; ++v) {
    const double r = truth.col(v).head<2>().norm();
    if (r < 5 * spacing) {
      fixed[v] = 0;
      grid.positions(2, v) += 0.5 * spacing * (1 - r / (5 * spacing));
    }
  }
  const RestorationChoice choice =
      ChooseRestoration(grid.positions, grid.triangles, EnergyOptions(), fixed,
                        RestorationOptions(), StoppingRules());
  ASSERT_EQ(choice.num_patches, 4);
  ASSERT_GE(choice.chosen, 0);
  const RestorationCandidate& chosen = choice.candidates[choice.chosen];
  EXPECT_EQ(chosen.start_weights, LaplacianWeights::kUniform);
  EXPECT_EQ(chosen.scale, 0);
  EXPECT_LT(chosen.patch_error, 1e-9);
  for (const RestorationCandidate& other : choice.candidates) {
    if (&other != &chosen) {
      EXPECT_GT(other.patch_error, 1e-6);
    }
  }
  const MeshTopology topology = BuildTopology(grid);
  const WillmoreEnergy energy(topology, EnergyOptions());
  Eigen::Matrix3Xd x = grid.positions;
  RestorationChoice reported;
  const SolveSummary summary =
      RestoreAlongNormals(grid, energy, EnergyOptions(), fixed,
                          RestorationOptions(), StoppingRules(), &x, &reported);
  EXPECT_EQ(reported.chosen, choice.chosen);
  EXPECT_EQ(summary.termination, Termination::kConvergence);
  EXPECT_LT((x - truth).cwiseAbs().maxCoeff(), 1e-12);
}

// On a sphere every known patch is a cap of the sphere, a Willmore
// surface: the Willmore patch rebuilds them closer than either fair.
TEST(ChooseRestorationTest, SphereTakesTheWillmorePatch) {
  const TriangleMesh sphere = Icosphere(4);
  std::vector<char> fixed(sphere.num_vertices(), 1);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    fixed[v] = sphere.positions(2, v) <= 0.8;
  const RestorationChoice choice =
      ChooseRestoration(sphere.positions, sphere.triangles, EnergyOptions(),
                        fixed, RestorationOptions(), StoppingRules());
  ASSERT_EQ(choice.num_patches, 4);
  ASSERT_GE(choice.chosen, 0);
  EXPECT_TRUE(std::isinf(choice.candidates[choice.chosen].scale));
  for (const RestorationCandidate& c : choice.candidates) {
    if (c.scale == 0) {
      EXPECT_GT(c.patch_error, choice.candidates[choice.chosen].patch_error);
    }
  }
  // The patches on two threads: the same figures to the bit.
  EnergyOptions two_threads;
  two_threads.num_threads = 2;
  const RestorationChoice threaded =
      ChooseRestoration(sphere.positions, sphere.triangles, two_threads, fixed,
                        RestorationOptions(), StoppingRules());
  ASSERT_EQ(threaded.candidates.size(), choice.candidates.size());
  for (size_t k = 0; k < choice.candidates.size(); ++k) {
    EXPECT_EQ(threaded.candidates[k].patch_error,
              choice.candidates[k].patch_error);
  }
}

// Two regions restored at once: the patches are as large as the larger
// (each region is a problem of its own size), not as both together.
TEST(ChooseRestorationTest, PatchesTakeTheLargestPartsSize) {
  const TriangleMesh sphere = Icosphere(4);
  std::vector<char> fixed(sphere.num_vertices(), 1);
  int north = 0, south = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const double z = sphere.positions(2, v);
    if (z > 0.9) {
      fixed[v] = 0;
      ++north;
    } else if (z < -0.95) {
      fixed[v] = 0;
      ++south;
    }
  }
  ASSERT_GT(north, south);
  ASSERT_GT(south, 5);
  const RestorationChoice choice =
      ChooseRestoration(sphere.positions, sphere.triangles, EnergyOptions(),
                        fixed, RestorationOptions(), StoppingRules());
  EXPECT_EQ(choice.patch_size, north);
  EXPECT_GT(choice.num_patches, 0);
}

// Where no known patch of the region's size fits (half of a small sphere
// freed), nothing is chosen and the restoration is the one the options
// name, to the bit.
TEST(ChooseRestorationTest, NoRoomKeepsTheGivenRestoration) {
  const TriangleMesh sphere = Icosphere(3);
  std::vector<char> fixed(sphere.num_vertices(), 1);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    fixed[v] = sphere.positions(2, v) <= 0;
  const MeshTopology topology = BuildTopology(sphere);
  const WillmoreEnergy energy(topology, EnergyOptions());
  Eigen::Matrix3Xd chosen = sphere.positions, given = sphere.positions;
  RestorationChoice choice;
  RestoreAlongNormals(sphere, energy, EnergyOptions(), fixed,
                      RestorationOptions(), StoppingRules(), &chosen, &choice);
  EXPECT_EQ(choice.num_patches, 0);
  EXPECT_EQ(choice.chosen, -1);
  RestorationOptions no_choice;
  no_choice.choose_by_patches = false;
  RestoreAlongNormals(sphere, energy, EnergyOptions(), fixed, no_choice,
                      StoppingRules(), &given);
  EXPECT_EQ(chosen, given);
}

}  // namespace
}  // namespace willmore
