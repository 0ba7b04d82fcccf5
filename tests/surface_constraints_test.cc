#include "willmore/surface_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "willmore/errors.h"
#include "willmore/shapes.h"

namespace willmore {
namespace {

TriangleMesh NoisyMesh() { return NoisyIcosphere(2, 0.05, 7); }

double Area(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t) {
  return AreaAndGradient(x, t, nullptr);
}
double Volume(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t) {
  return VolumeAndGradient(x, t, nullptr);
}

TEST(SurfaceConstraintsTest, CubeMeasuresAndReducedVolumeMatchClosedForms) {
  const TriangleMesh cube = TriangulatedCube();
  const double area = Area(cube.positions, cube.triangles);
  const double volume = Volume(cube.positions, cube.triangles);
  // The cube's side is whatever TriangulatedCube makes it: A = 6 s^2,
  // V = s^3.
  const double side = std::sqrt(area / 6);
  EXPECT_NEAR(volume, side * side * side, 1e-12);
  // v = 6 sqrt(pi) s^3 / (6 s^2)^1.5 = sqrt(pi / 6).
  EXPECT_NEAR(ReducedVolume(area, volume), std::sqrt(M_PI / 6), 1e-14);
  EXPECT_NEAR(ReducedVolume(4 * M_PI, 4 * M_PI / 3), 1, 1e-15);
  EXPECT_NEAR(VolumeForReducedVolume(area, ReducedVolume(area, volume)), volume,
              1e-13);
}

TEST(SurfaceConstraintsTest, VolumeIsTranslationInvariantFarFromTheOrigin) {
  TriangleMesh mesh = NoisyMesh();
  const double volume = Volume(mesh.positions, mesh.triangles);
  mesh.positions.colwise() += Eigen::Vector3d(1e6, -2e6, 3e6);
  EXPECT_NEAR(Volume(mesh.positions, mesh.triangles), volume, 1e-9 * volume);
}

TEST(SurfaceConstraintsTest, GradientsMatchCentralDifferences) {
  const TriangleMesh mesh = NoisyMesh();
  Eigen::Matrix3Xd area_gradient, volume_gradient;
  AreaAndGradient(mesh.positions, mesh.triangles, &area_gradient);
  VolumeAndGradient(mesh.positions, mesh.triangles, &volume_gradient);
  const double h = 1e-6;
  double worst_area = 0, worst_volume = 0;
  for (int v = 0; v < mesh.positions.cols(); v += 7) {
    for (int c = 0; c < 3; ++c) {
      Eigen::Matrix3Xd plus = mesh.positions, minus = mesh.positions;
      plus(c, v) += h;
      minus(c, v) -= h;
      const double area_fd =
          (Area(plus, mesh.triangles) - Area(minus, mesh.triangles)) / (2 * h);
      const double volume_fd =
          (Volume(plus, mesh.triangles) - Volume(minus, mesh.triangles)) /
          (2 * h);
      worst_area =
          std::max(worst_area, std::abs(area_fd - area_gradient(c, v)));
      worst_volume =
          std::max(worst_volume, std::abs(volume_fd - volume_gradient(c, v)));
    }
  }
  EXPECT_LT(worst_area, 1e-8);
  EXPECT_LT(worst_volume, 1e-8);
}

TEST(SurfaceConstraintsTest, ProjectionMeetsTheTargetsAndHoldsFixedVertices) {
  const TriangleMesh mesh = NoisyMesh();
  std::vector<char> fixed(mesh.positions.cols(), 0);
  for (int v = 0; v < mesh.positions.cols(); v += 5) fixed[v] = 1;
  SurfaceConstraints targets;
  targets.area = 1.1 * Area(mesh.positions, mesh.triangles);
  targets.volume = 1.05 * Volume(mesh.positions, mesh.triangles);
  const ConstraintProjector projector(mesh.triangles, fixed, targets);
  Eigen::Matrix3Xd x = mesh.positions;
  ASSERT_TRUE(projector.Project(&x));
  EXPECT_NEAR(Area(x, mesh.triangles) / *targets.area, 1, 1e-13);
  EXPECT_NEAR(Volume(x, mesh.triangles) / *targets.volume, 1, 1e-13);
  for (int v = 0; v < x.cols(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(x.col(v), mesh.positions.col(v)) << v;
    }
  }
}

TEST(SurfaceConstraintsTest, UnreachableTargetsLeaveThePositionsAlone) {
  const TriangleMesh mesh = NoisyMesh();
  // Every vertex but one held: the area cannot halve.
  std::vector<char> fixed(mesh.positions.cols(), 1);
  fixed[0] = 0;
  SurfaceConstraints targets;
  targets.area = 0.5 * Area(mesh.positions, mesh.triangles);
  const ConstraintProjector projector(mesh.triangles, fixed, targets);
  Eigen::Matrix3Xd x = mesh.positions;
  EXPECT_FALSE(projector.Project(&x, 1e-14, 10));
  EXPECT_EQ(x, mesh.positions);
}

TEST(SurfaceConstraintsTest, GradientFitRecoversKnownMultipliers) {
  const TriangleMesh mesh = NoisyMesh();
  Eigen::Matrix3Xd area_gradient, volume_gradient;
  AreaAndGradient(mesh.positions, mesh.triangles, &area_gradient);
  VolumeAndGradient(mesh.positions, mesh.triangles, &volume_gradient);
  SurfaceConstraints targets;
  targets.area = 3.0;
  targets.volume = 0.7;
  const ConstraintProjector projector(
      mesh.triangles, std::vector<char>(mesh.positions.cols(), 0), targets);
  // grad W = p grad V - sigma grad A with p = 2, sigma = -3.
  Eigen::Matrix3Xd gradient = 2 * volume_gradient + 3 * area_gradient;
  const ConstraintMultipliers m =
      projector.Multipliers(mesh.positions, gradient);
  EXPECT_NEAR(m.pressure, 2, 1e-9);
  EXPECT_NEAR(m.tension, -3, 1e-9);
  EXPECT_LT(m.stationarity, 1e-9);
  // A tangential part survives the projection, orthogonal to both.
  std::mt19937 random(3);
  std::normal_distribution<double> normal(0, 1);
  Eigen::Matrix3Xd noise(3, mesh.positions.cols());
  for (int i = 0; i < noise.size(); ++i) noise.data()[i] = normal(random);
  gradient += noise;
  projector.ProjectGradient(mesh.positions, &gradient);
  EXPECT_NEAR(gradient.cwiseProduct(area_gradient).sum(), 0,
              1e-9 * gradient.norm() * area_gradient.norm());
  EXPECT_NEAR(gradient.cwiseProduct(volume_gradient).sum(), 0,
              1e-9 * gradient.norm() * volume_gradient.norm());
}

TEST(SurfaceConstraintsTest, RequestsResolveToTargetsOrAreRefused) {
  ConstraintRequest keep;
  keep.keep_area = keep.keep_volume = true;
  SurfaceConstraints c = ResolveConstraints(keep, 5, 1);
  EXPECT_EQ(*c.area, 5);
  EXPECT_EQ(*c.volume, 1);
  ConstraintRequest reduced;
  reduced.reduced_volume = 0.62;
  c = ResolveConstraints(reduced, 5, 1);
  EXPECT_EQ(*c.area, 5);
  EXPECT_NEAR(ReducedVolume(*c.area, *c.volume), 0.62, 1e-15);
  const auto refused = [](ConstraintRequest request) {
    try {
      ResolveConstraints(request, 5, 1);
    } catch (const OptionsError&) {
      return true;
    }
    return false;
  };
  ConstraintRequest bad;
  bad.area = -1;
  EXPECT_TRUE(refused(bad));
  bad = {};
  bad.volume = 0;
  EXPECT_TRUE(refused(bad));
  bad = {};
  bad.reduced_volume = 1.01;
  EXPECT_TRUE(refused(bad));
  bad = {};
  bad.keep_volume = true;
  bad.volume = 2;
  EXPECT_TRUE(refused(bad));
  bad = {};
  bad.area = 1;
  bad.volume = 1;  // v = 10.6: larger than a sphere's
  EXPECT_TRUE(refused(bad));
}

TEST(SurfaceConstraintsTest, VolumeNeedsAClosedOutwardOrientedMesh) {
  SurfaceConstraints volume;
  volume.volume = 1;
  const TriangleMesh sphere = Icosphere(2);
  EXPECT_EQ(ConstraintRefusal(volume, sphere.positions, sphere.triangles), "");
  SurfaceConstraints area;
  area.area = 1;
  const TriangleMesh fan = RegularPolygonFan(6);
  EXPECT_EQ(ConstraintRefusal(area, fan.positions, fan.triangles), "");
  EXPECT_NE(ConstraintRefusal(volume, fan.positions, fan.triangles)
                .find("needs a closed mesh"),
            std::string::npos);
  TriangleMesh inward = sphere;
  inward.triangles.row(1).swap(inward.triangles.row(2));
  EXPECT_NE(ConstraintRefusal(volume, inward.positions, inward.triangles)
                .find("point inward"),
            std::string::npos);
  TriangleMesh one_flipped = sphere;
  std::swap(one_flipped.triangles(1, 0), one_flipped.triangles(2, 0));
  EXPECT_NE(
      ConstraintRefusal(volume, one_flipped.positions, one_flipped.triangles)
          .find("consistently oriented"),
      std::string::npos);
}

TEST(SurfaceConstraintsTest, SpheroidsHaveTheirReducedVolume) {
  for (const bool oblate : {true, false}) {
    const TriangleMesh mesh = Spheroid(2, 0.7, oblate);
    EXPECT_NEAR(ReducedVolume(Area(mesh.positions, mesh.triangles),
                              Volume(mesh.positions, mesh.triangles)),
                0.7, 1e-10);
    const double height =
        mesh.positions.row(2).maxCoeff() - mesh.positions.row(2).minCoeff();
    EXPECT_EQ(height < 2, oblate);
  }
}

}  // namespace
}  // namespace willmore
