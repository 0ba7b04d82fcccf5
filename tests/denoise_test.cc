// Willmore denoising (willmore/denoise.h) against closed forms: the exact
// sphere and torus the noise was added to, the input's volume, and the
// result's invariance under scaling.
#include "willmore/denoise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "willmore/mesh_distance.h"
#include "willmore/mesh_io.h"
#include "willmore/mesh_measures.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

// Every vertex moved along its normal by a Gaussian of deviation
// amplitude * (median edge).
TriangleMesh WithNormalNoise(TriangleMesh mesh, double amplitude,
                             unsigned seed) {
  const double h = SummarizeEdgeLengths(mesh.positions, mesh.triangles).median;
  const Eigen::Matrix3Xd normals =
      VertexNormals(mesh.positions, mesh.triangles);
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0, amplitude * h);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    mesh.positions.col(v) += gaussian(random) * normals.col(v);
  return mesh;
}

Eigen::Matrix3Xd DenoiseClosed(const TriangleMesh& mesh,
                               const DenoiseOptions& options,
                               DenoiseSummary* summary = nullptr) {
  const WillmoreEnergy energy(BuildTopology(mesh), EnergyOptions());
  Eigen::Matrix3Xd x = mesh.positions;
  const DenoiseSummary s =
      Denoise(energy, mesh.triangles, std::vector<char>(x.cols(), 0), options,
              StoppingRules(), &x);
  if (summary) *summary = s;
  return x;
}

double MeanSphereDistance(const Eigen::Matrix3Xd& x) {
  return (x.colwise().norm().array() - 1).abs().mean();
}

TEST(VertexNormalsTest, SphereNormalsAreRadial) {
  const TriangleMesh sphere = Icosphere(3);
  const Eigen::Matrix3Xd n = VertexNormals(sphere.positions, sphere.triangles);
  for (int v = 0; v < n.cols(); ++v) {
    EXPECT_NEAR(n.col(v).norm(), 1, 1e-12);
    EXPECT_GT(n.col(v).dot(sphere.positions.col(v).normalized()), 0.999);
  }
}

// The estimate is of the deviation that was put in, within 15%, at three
// amplitudes; on the clean sphere it is a small fraction of that.
TEST(EstimateNormalNoiseTest, FindsTheDeviationThatWasAdded) {
  const TriangleMesh sphere = Icosphere(4);
  const double h =
      SummarizeEdgeLengths(sphere.positions, sphere.triangles).median;
  for (double amplitude : {0.1, 0.2, 0.3}) {
    const TriangleMesh noisy = WithNormalNoise(sphere, amplitude, 5);
    EXPECT_NEAR(EstimateNormalNoise(noisy.positions, noisy.triangles) / h,
                amplitude, 0.15 * amplitude);
  }
  EXPECT_LT(EstimateNormalNoise(sphere.positions, sphere.triangles) / h, 0.02);
}

// The noisy icosphere: the distance to the exact sphere falls at least
// twofold (measured: 0.160 h to 0.029 h at this noise), the volume is the
// input's to 1e-9 relative, and the flow moved about as far as the noise.
TEST(DenoiseTest, NoisySphereComesBackAndKeepsItsVolume) {
  const TriangleMesh noisy = WithNormalNoise(Icosphere(4), 0.2, 3);
  DenoiseSummary summary;
  const Eigen::Matrix3Xd x = DenoiseClosed(noisy, DenoiseOptions(), &summary);
  const double before = MeanSphereDistance(noisy.positions);
  const double after = MeanSphereDistance(x);
  EXPECT_LT(after, 0.5 * before) << before << " -> " << after;
  const double v0 = EnclosedVolume(noisy.positions, noisy.triangles);
  EXPECT_NEAR(EnclosedVolume(x, noisy.triangles) / v0, 1, 1e-9);
  EXPECT_TRUE(summary.volume_rescaled);
  EXPECT_LT(summary.solve.final_W, 0.2 * summary.solve.initial_W);
  // The last step is cut back linearly in the distance, which is convex in
  // the cut: close to the target, not on it.
  EXPECT_NEAR(summary.moved / summary.noise, 1, 0.01);
  EXPECT_GT(summary.solves, 1);
}

// On a mesh large enough for two threads (40,962 vertices: the energy
// splits into two shares), the noise falls as above and the result is the
// one-thread run's up to roundoff: the threads change W's summation order
// only, which LBFGS carries into its iterates (measured: 4e-14 h RMS apart),
// while a share left out or done twice would move whole regions (leaving
// ten of the energy's diamonds out gave 2e-3 h).
TEST(DenoiseTest, TwoThreadsOnALargeSphereAgreeWithOne) {
  const TriangleMesh noisy = WithNormalNoise(Icosphere(6), 0.2, 3);
  const double h =
      SummarizeEdgeLengths(noisy.positions, noisy.triangles).median;
  const MeshTopology topology = BuildTopology(noisy);
  Eigen::Matrix3Xd result[2];
  for (int threads : {1, 2}) {
    EnergyOptions energy_options;
    energy_options.num_threads = threads;
    const WillmoreEnergy energy(topology, energy_options);
    ASSERT_EQ(energy.num_threads(), threads);
    Eigen::Matrix3Xd& x = result[threads - 1];
    x = noisy.positions;
    // One step of a fixed time, to keep the test short.
    DenoiseOptions options;
    options.scale = 0.6;
    options.steps = 1;
    Denoise(energy, noisy.triangles, std::vector<char>(x.cols(), 0), options,
            StoppingRules(), &x);
    const double before = MeanSphereDistance(noisy.positions);
    const double after = MeanSphereDistance(x);
    EXPECT_LT(after, 0.5 * before)
        << threads << ": " << before << " -> " << after;
    EXPECT_NEAR(EnclosedVolume(x, noisy.triangles) /
                    EnclosedVolume(noisy.positions, noisy.triangles),
                1, 1e-9);
  }
  const double rms =
      std::sqrt((result[1] - result[0]).colwise().squaredNorm().mean());
  std::printf(
      "mean distance to the sphere: %.5f h (one thread), %.5f h "
      "(two); RMS difference %.3g h\n",
      MeanSphereDistance(result[0]) / h, MeanSphereDistance(result[1]) / h,
      rms / h);
  EXPECT_LT(rms, 1e-6 * h);
}

// A sphere whose vertices lie on it exactly but whose triangles are far from
// Delaunay (the icosphere twisted about its axis, each vertex turned by an
// angle that grows with its height): W is then mostly the triangulation's,
// and the flow on the flipped triangles comes closer to the exact sphere
// than the flow on the mesh's own; both keep the input's volume on the
// input's triangles.
TEST(DenoiseTest, FlippedTrianglesBringATwistedSphereCloser) {
  TriangleMesh sphere = Icosphere(4);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const Eigen::Vector3d p = sphere.positions.col(v);
    const double angle = 0.6 * std::sin(3 * p.z());
    sphere.positions.col(v)
        << std::cos(angle) * p.x() - std::sin(angle) * p.y(),
        std::sin(angle) * p.x() + std::cos(angle) * p.y(), p.z();
  }
  const TriangleMesh noisy = WithNormalNoise(sphere, 0.2, 3);
  const MeshTopology topology = BuildTopology(noisy);
  const WillmoreEnergy energy(topology, EnergyOptions());
  const std::vector<char> fixed(noisy.num_vertices(), 0);
  const double v0 = EnclosedVolume(noisy.positions, noisy.triangles);
  double distance[2];
  for (const bool flip : {false, true}) {
    DenoiseOptions options;
    options.flip_edges = flip;
    Eigen::Matrix3Xd x = noisy.positions;
    const DenoiseSummary summary = DenoiseOverFreeRegion(
        noisy, energy, EnergyOptions(), fixed, options, StoppingRules(), &x);
    distance[flip] = MeanSphereDistance(x);
    EXPECT_NEAR(EnclosedVolume(x, noisy.triangles) / v0, 1, 1e-9);
    EXPECT_EQ(summary.flipped_edges > 0, flip);
    EXPECT_NEAR(summary.solve.final_W, energy.Evaluate(x), 1e-9);
  }
  EXPECT_LT(distance[1], 0.8 * distance[0])
      << distance[0] << " -> " << distance[1];
  EXPECT_LT(distance[1], 0.5 * MeanSphereDistance(noisy.positions));
}

// A noisy torus of revolution R = 3, r = 1 keeps both radii within 1%:
// on the uniform grid of angles, the mean distance to the axis is R and
// the mean distance to the centre circle is r.
TEST(DenoiseTest, NoisyTorusKeepsItsRadii) {
  const TriangleMesh noisy =
      WithNormalNoise(TorusOfRevolution(3, 1, 24, 72), 0.2, 4);
  const Eigen::Matrix3Xd x = DenoiseClosed(noisy, DenoiseOptions());
  double R = 0;
  for (int v = 0; v < x.cols(); ++v)
    R += std::hypot(x(0, v), x(1, v)) / x.cols();
  double r = 0;
  for (int v = 0; v < x.cols(); ++v)
    r += std::hypot(std::hypot(x(0, v), x(1, v)) - R, x(2, v)) / x.cols();
  EXPECT_NEAR(R, 3, 0.03);
  EXPECT_NEAR(r, 1, 0.01);
}

// W is scale-invariant and the time step is read in edge lengths: the
// result on a copy scaled by 1e-3 or 1e3 is the result scaled, up to the
// solver's tolerance (roundoff can move a stop by an LBFGS iteration:
// measured up to 1e-4 of an edge).  A time step not read in edge lengths
// would change the result by a good part of the noise (0.2 edges) here.
TEST(DenoiseTest, SameScaleGivesTheSameResultUpToScale) {
  const TriangleMesh noisy = WithNormalNoise(Icosphere(3), 0.2, 6);
  const double h =
      SummarizeEdgeLengths(noisy.positions, noisy.triangles).median;
  for (bool fixed_time : {false, true}) {
    DenoiseOptions options;
    if (fixed_time) options.scale = 0.8;
    // Along the normals only in one of the two, to cover both kinds of step.
    if (fixed_time) options.tangential_stiffness = INFINITY;
    const Eigen::Matrix3Xd reference = DenoiseClosed(noisy, options);
    for (double factor : {1e-3, 1e3}) {
      TriangleMesh scaled = noisy;
      scaled.positions *= factor;
      const Eigen::Matrix3Xd x = DenoiseClosed(scaled, options) / factor;
      EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-3 * h)
          << "factor " << factor << (fixed_time ? ", fixed time" : "");
    }
  }
}

// Held vertices stay, and with some held the volume is not rescaled.
TEST(DenoiseTest, HeldVerticesStay) {
  const TriangleMesh noisy = WithNormalNoise(Icosphere(3), 0.2, 7);
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  std::vector<char> fixed(noisy.num_vertices(), 0);
  for (int v = 0; v < noisy.num_vertices(); v += 3) fixed[v] = 1;
  Eigen::Matrix3Xd x = noisy.positions;
  const DenoiseSummary summary = Denoise(energy, noisy.triangles, fixed,
                                         DenoiseOptions(), StoppingRules(), &x);
  for (int v = 0; v < noisy.num_vertices(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(x.col(v), noisy.positions.col(v)) << v;
    }
  }
  EXPECT_FALSE(summary.volume_rescaled);
  EXPECT_LT(MeanSphereDistance(x), MeanSphereDistance(noisy.positions));
}

// Along the normals only (infinite tangential stiffness) each vertex stays
// on the line through its noisy position along its noisy normal in the
// first step: with one fixed step, every displacement is parallel to the
// input's normal.
TEST(DenoiseTest, InfiniteTangentialStiffnessMovesAlongTheNormals) {
  const TriangleMesh noisy = WithNormalNoise(Icosphere(3), 0.2, 8);
  DenoiseOptions options;
  options.tangential_stiffness = INFINITY;
  options.scale = 0.5;
  options.steps = 1;
  options.keep_volume = false;
  const Eigen::Matrix3Xd x = DenoiseClosed(noisy, options);
  const Eigen::Matrix3Xd n = VertexNormals(noisy.positions, noisy.triangles);
  double largest = 0;
  for (int v = 0; v < x.cols(); ++v) {
    const Eigen::Vector3d d = x.col(v) - noisy.positions.col(v);
    largest = std::max(largest, d.norm());
    EXPECT_LT(d.cross(n.col(v)).norm(), 1e-12 * (1 + d.norm())) << v;
  }
  EXPECT_GT(largest, 0);
}

// Faces turned against the truth's normals: their normal at `x` has a
// negative dot product with the same face's normal on `truth`.
int FacesTurnedAgainst(const TriangleMesh& truth, const Eigen::Matrix3Xd& x) {
  int turned = 0;
  for (int t = 0; t < truth.num_triangles(); ++t) {
    auto normal = [&](const Eigen::Matrix3Xd& p) -> Eigen::Vector3d {
      const Eigen::Vector3d a = p.col(truth.triangles(0, t));
      return (p.col(truth.triangles(1, t)) - a)
          .cross(p.col(truth.triangles(2, t)) - a);
    };
    turned += normal(x).dot(normal(truth.positions)) < 0;
  }
  return turned;
}

// camel-head's thin triangles (angles down to a few degrees) under 0.2 h
// of noise along the normals: W lets a thin triangle's apex cross its base,
// so without the orientation term the flow turned several times more faces
// against the truth than the noise had; with it, no more than the noise,
// and no farther from the truth.
TEST(DenoiseTest, ThinTrianglesDoNotTurnOver) {
  const std::string path =
      std::string(WILLMORE_SHARED_MESHES) + "/camel-head.off";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " is not here";
  const TriangleMesh truth = ReadMesh(path);
  const TriangleMesh noisy = WithNormalNoise(truth, 0.2, 3);
  const MeshTopology topology = BuildTopology(noisy);
  const WillmoreEnergy energy(topology, EnergyOptions());
  // An open mesh: its loops and the ring next to them are held.
  std::vector<char> fixed(noisy.num_vertices(), 0);
  for (const BoundaryEdge& e : topology.boundary_edges) {
    fixed[e.from] = fixed[e.to] = fixed[e.opposite] = 1;
  }
  auto denoised = [&](double orientation_weight) {
    DenoiseOptions options;
    options.orientation_weight = orientation_weight;
    Eigen::Matrix3Xd x = noisy.positions;
    Denoise(energy, noisy.triangles, fixed, options, StoppingRules(), &x);
    return x;
  };
  const Eigen::Matrix3Xd kept = denoised(DenoiseOptions().orientation_weight);
  const Eigen::Matrix3Xd free_to_turn = denoised(0);
  const int noise_turned = FacesTurnedAgainst(truth, noisy.positions);
  const int kept_turned = FacesTurnedAgainst(truth, kept);
  const int free_turned = FacesTurnedAgainst(truth, free_to_turn);
  EXPECT_LE(kept_turned, noise_turned);
  EXPECT_GT(free_turned, 2 * noise_turned);
  const SurfaceDistance distance(truth);
  auto mean_distance = [&](const Eigen::Matrix3Xd& x) {
    double sum = 0;
    for (int v = 0; v < x.cols(); ++v) sum += distance(x.col(v));
    return sum / x.cols();
  };
  EXPECT_LE(mean_distance(kept), 1.05 * mean_distance(free_to_turn));
  EXPECT_LT(mean_distance(kept), 0.7 * mean_distance(noisy.positions));
  RecordProperty("turned", std::to_string(kept_turned) + " (noise " +
                               std::to_string(noise_turned) + ", without " +
                               std::to_string(free_turned) + ")");
}

// The shared torus of revolution (R = 1, r = 0.25 about the y axis) under
// 0.3 h of noise along the normals, denoised as the command does: the flow
// thins a triangle to about a quarter of the input's smallest angle, and
// the tangential relaxation that follows brings every triangle back above
// half of it, as close to the exact torus, with the volume held.
TEST(DenoiseTest, TrianglesTheFlowThinsAreRelaxed) {
  const std::string path = std::string(WILLMORE_SHARED_MESHES) + "/torus.obj";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " is not here";
  const TriangleMesh noisy = WithNormalNoise(ReadMesh(path), 0.3, 3);
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  const std::vector<char> fixed(noisy.num_vertices(), 0);
  auto denoised = [&](int relaxation_steps, DenoiseSummary* summary) {
    DenoiseOptions options;
    options.relaxation_steps = relaxation_steps;
    Eigen::Matrix3Xd x = noisy.positions;
    *summary = DenoiseOverFreeRegion(noisy, energy, EnergyOptions(), fixed,
                                     options, StoppingRules(), &x);
    return x;
  };
  auto torus_distance = [](const Eigen::Matrix3Xd& x) {
    double sum = 0;
    for (int v = 0; v < x.cols(); ++v)
      sum += std::abs(std::hypot(std::hypot(x(0, v), x(2, v)) - 1, x(1, v)) -
                      0.25);
    return sum / x.cols();
  };
  DenoiseSummary thinned_summary, relaxed_summary;
  const Eigen::Matrix3Xd thinned = denoised(0, &thinned_summary);
  const Eigen::Matrix3Xd relaxed =
      denoised(DenoiseOptions().relaxation_steps, &relaxed_summary);
  const double input_angle =
      SmallestTriangleAngle(noisy.positions, noisy.triangles);
  EXPECT_FALSE(thinned_summary.relaxed_tangentially);
  EXPECT_LT(SmallestTriangleAngle(thinned, noisy.triangles),
            kSoundAngleFraction * input_angle);
  EXPECT_TRUE(relaxed_summary.relaxed_tangentially);
  EXPECT_GE(SmallestTriangleAngle(relaxed, noisy.triangles),
            kSoundAngleFraction * input_angle);
  EXPECT_LE(torus_distance(relaxed), 1.02 * torus_distance(thinned));
  EXPECT_LT(torus_distance(relaxed), 0.5 * torus_distance(noisy.positions));
  EXPECT_NEAR(
      EnclosedVolume(relaxed, noisy.triangles),
      EnclosedVolume(noisy.positions, noisy.triangles),
      1e-9 * std::abs(EnclosedVolume(noisy.positions, noisy.triangles)));
}

// Isotropic noise also moves the vertices within the surface, and W, which
// sees circles, pulls on the ragged triangles: relaxing the input in its
// tangent planes first brings the noisy sphere closer to the exact one
// (measured: 0.018 h against 0.034 h at 0.2 h of noise), with the input's
// volume held.
TEST(DenoiseTest, RelaxingTheInputHelpsWithIsotropicNoise) {
  TriangleMesh noisy = Icosphere(4);
  const double h =
      SummarizeEdgeLengths(noisy.positions, noisy.triangles).median;
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian(0, 0.2 * h);
  for (int v = 0; v < noisy.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c) noisy.positions(c, v) += gaussian(random);
  const WillmoreEnergy energy(BuildTopology(noisy), EnergyOptions());
  const std::vector<char> fixed(noisy.num_vertices(), 0);
  auto denoised = [&](int input_relaxation_steps) {
    DenoiseOptions options;
    options.input_relaxation_steps = input_relaxation_steps;
    Eigen::Matrix3Xd x = noisy.positions;
    DenoiseOverFreeRegion(noisy, energy, EnergyOptions(), fixed, options,
                          StoppingRules(), &x);
    return x;
  };
  const Eigen::Matrix3Xd plain = denoised(0);
  const Eigen::Matrix3Xd relaxed = denoised(3);
  EXPECT_LT(MeanSphereDistance(relaxed), 0.75 * MeanSphereDistance(plain));
  const double volume = EnclosedVolume(noisy.positions, noisy.triangles);
  EXPECT_NEAR(EnclosedVolume(relaxed, noisy.triangles), volume, 1e-9 * volume);
  RecordProperty("distances",
                 std::to_string(MeanSphereDistance(relaxed) / h) +
                     " h against " +
                     std::to_string(MeanSphereDistance(plain) / h));
}

TEST(DenoiseTest, InvalidOptionsAreNamed) {
  std::string why;
  DenoiseOptions options;
  EXPECT_TRUE(ValidateDenoiseOptions(options, &why));
  options.scale = -1;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("scale"), std::string::npos);
  options = DenoiseOptions();
  options.discrepancy = 0;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  options = DenoiseOptions();
  options.noise = NAN;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  options = DenoiseOptions();
  options.steps = 0;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  options = DenoiseOptions();
  options.tangential_stiffness = 0;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("tangential"), std::string::npos);
  options = DenoiseOptions();
  options.orientation_weight = -1;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("orientation weight"), std::string::npos);
  options = DenoiseOptions();
  options.orientation_floor = 1;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("orientation floor"), std::string::npos);
  options = DenoiseOptions();
  options.flip_tolerance = NAN;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("flips' tolerance"), std::string::npos);
  options = DenoiseOptions();
  options.flip_smoothing = -1;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("flips' smoothing"), std::string::npos);
  options = DenoiseOptions();
  options.reference_smoothing = -1;
  EXPECT_FALSE(ValidateDenoiseOptions(options, &why));
  EXPECT_NE(why.find("smoothing"), std::string::npos);
}

}  // namespace
}  // namespace willmore
