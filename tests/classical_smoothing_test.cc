// The baseline smoothers of the denoising benchmark, on a flat grid whose
// truth is the plane z = 0.
#include "willmore/classical_smoothing.h"

#include <gtest/gtest.h>

#include <random>

#include "willmore/shapes.h"

namespace willmore {
namespace {

// An n x n grid of unit squares, each cut by a diagonal, in z = 0; the
// border vertices are marked in *border.
void FlatGrid(int n, Eigen::Matrix3Xd* x, Eigen::Matrix3Xi* t,
              std::vector<char>* border) {
  x->resize(3, n * n);
  border->assign(n * n, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      x->col(i * n + j) = Eigen::Vector3d(i, j, 0);
      (*border)[i * n + j] = i == 0 || j == 0 || i == n - 1 || j == n - 1;
    }
  }
  t->resize(3, 2 * (n - 1) * (n - 1));
  int f = 0;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + n, c = a + n + 1, d = a + 1;
      t->col(f++) = Eigen::Vector3i(a, b, c);
      t->col(f++) = Eigen::Vector3i(a, c, d);
    }
  }
}

double RmsHeight(const Eigen::Matrix3Xd& x) {
  return std::sqrt(x.row(2).squaredNorm() / x.cols());
}

void AddHeightNoise(double sigma, const std::vector<char>& border,
                    Eigen::Matrix3Xd* x) {
  std::mt19937 random(11);
  std::normal_distribution<double> gaussian(0, sigma);
  for (int v = 0; v < x->cols(); ++v) {
    if (!border[v]) (*x)(2, v) += gaussian(random);
  }
}

TEST(ClassicalSmoothingTest, APlaneIsAFixedPointOfBoth) {
  Eigen::Matrix3Xd x;
  Eigen::Matrix3Xi t;
  std::vector<char> border;
  FlatGrid(12, &x, &t, &border);
  Eigen::Matrix3Xd y = x;
  BilateralNormalFilter(t, 0.35, 10, 20, border, &y);
  EXPECT_LT(RmsHeight(y), 1e-15);
  // The umbrella step moves a grid vertex with an uneven ring in the
  // plane, but never out of it.
  y = x;
  TaubinSmooth(t, 0.5, -0.53, 10, border, &y);
  EXPECT_LT(RmsHeight(y), 1e-15);
}

TEST(ClassicalSmoothingTest, BothRemoveHeightNoiseAndKeepTheBorder) {
  Eigen::Matrix3Xd x;
  Eigen::Matrix3Xi t;
  std::vector<char> border;
  FlatGrid(20, &x, &t, &border);
  AddHeightNoise(0.1, border, &x);
  const double noisy = RmsHeight(x);
  for (int method = 0; method < 2; ++method) {
    Eigen::Matrix3Xd y = x;
    if (method == 0) {
      TaubinSmooth(t, 0.5, -0.53, 10, border, &y);
    } else {
      BilateralNormalFilter(t, 0.5, 10, 20, border, &y);
    }
    EXPECT_LT(RmsHeight(y), 0.5 * noisy) << method;
    for (int v = 0; v < x.cols(); ++v) {
      if (border[v]) {
        EXPECT_EQ(y.col(v), x.col(v));
      }
    }
  }
}

// The bi-Laplacian of a linear function vanishes (cotan weights at every
// interior vertex; uniform ones on this regular grid away from the border),
// so the fair of a noisy patch of a plane, held two rings deep, is the
// plane itself.
TEST(BiLaplacianFairTest, APlanePatchComesBackFlat) {
  Eigen::Matrix3Xd x;
  Eigen::Matrix3Xi t;
  std::vector<char> border;
  FlatGrid(16, &x, &t, &border);
  std::vector<char> fixed(x.cols(), 1);
  for (int i = 4; i < 12; ++i) {
    for (int j = 4; j < 12; ++j) fixed[i * 16 + j] = 0;
  }
  Eigen::Matrix3Xd noisy = x;
  AddHeightNoise(0.3, fixed, &noisy);
  ASSERT_GT(RmsHeight(noisy), 0.05);
  for (const auto weights :
       {LaplacianWeights::kCotangent, LaplacianWeights::kUniform}) {
    Eigen::Matrix3Xd y = noisy;
    ASSERT_TRUE(BiLaplacianFair(t, fixed, weights, &y));
    EXPECT_LT(y.row(2).cwiseAbs().maxCoeff(), 1e-9);
    for (int v = 0; v < x.cols(); ++v) {
      if (fixed[v]) {
        EXPECT_EQ(y.col(v), noisy.col(v));
      }
    }
  }
}

// L(L(x))_v at every vertex, straight from the definition in
// classical_smoothing.h (cotangents and barycentric areas read at `at`),
// with no matrix: an independent check of the fair's equations.
Eigen::Matrix3Xd BiLaplacianOf(const Eigen::Matrix3Xd& x,
                               const Eigen::Matrix3Xd& at,
                               const Eigen::Matrix3Xi& t,
                               LaplacianWeights weights) {
  const int n = static_cast<int>(x.cols());
  auto laplacian = [&](const Eigen::Matrix3Xd& y) {
    Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, n);
    Eigen::VectorXd measure = Eigen::VectorXd::Zero(n);
    for (int f = 0; f < t.cols(); ++f) {
      for (int c = 0; c < 3; ++c) {
        const int p = t(c, f), q = t((c + 1) % 3, f), r = t((c + 2) % 3, f);
        if (weights == LaplacianWeights::kUniform) {
          // Each interior edge is seen from both sides: half a weight each.
          sum.col(q) += 0.5 * (y.col(r) - y.col(q));
          sum.col(r) += 0.5 * (y.col(q) - y.col(r));
          continue;
        }
        const Eigen::Vector3d u = at.col(q) - at.col(p),
                              w = at.col(r) - at.col(p);
        const double cot = u.dot(w) / u.cross(w).norm();
        sum.col(q) += 0.5 * cot * (y.col(r) - y.col(q));
        sum.col(r) += 0.5 * cot * (y.col(q) - y.col(r));
        measure[p] += u.cross(w).norm() / 6;
      }
    }
    if (weights == LaplacianWeights::kUniform) {
      // On a closed mesh every edge has two sides, so the sums above are
      // sum_w (y_w - y_v); divide by the degree.
      std::vector<int> degree(n, 0);
      for (int f = 0; f < t.cols(); ++f)
        for (int c = 0; c < 3; ++c) degree[t(c, f)] += 1;  // = the degree
      for (int v = 0; v < n; ++v) measure[v] = degree[v];
    }
    for (int v = 0; v < n; ++v) sum.col(v) /= measure[v];
    return sum;
  };
  return laplacian(laplacian(x));
}

// On a closed, irregular mesh the fair's free vertices satisfy
// L(L(x))_v = 0 for both weightings, to roundoff, with the held vertices
// unchanged: a cap of a noisy icosphere, freed and faired.
TEST(BiLaplacianFairTest, FreeVerticesSolveTheBiLaplaceEquations) {
  const TriangleMesh sphere = NoisyIcosphere(3, 0.05, 7);
  std::vector<char> fixed(sphere.num_vertices(), 1);
  int num_free = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (sphere.positions(2, v) > 0.5) {
      fixed[v] = 0;
      ++num_free;
    }
  }
  ASSERT_GT(num_free, 30);
  for (const auto weights :
       {LaplacianWeights::kCotangent, LaplacianWeights::kUniform}) {
    Eigen::Matrix3Xd y = sphere.positions;
    ASSERT_TRUE(BiLaplacianFair(sphere.triangles, fixed, weights, &y));
    const Eigen::Matrix3Xd before = BiLaplacianOf(
        sphere.positions, sphere.positions, sphere.triangles, weights);
    const Eigen::Matrix3Xd after =
        BiLaplacianOf(y, sphere.positions, sphere.triangles, weights);
    double largest_before = 0, largest_after = 0;
    for (int v = 0; v < y.cols(); ++v) {
      if (fixed[v]) {
        EXPECT_EQ(y.col(v), sphere.positions.col(v));
        continue;
      }
      largest_before = std::max(largest_before, before.col(v).norm());
      largest_after = std::max(largest_after, after.col(v).norm());
    }
    EXPECT_GT(largest_before, 0.01);
    EXPECT_LT(largest_after, 1e-9 * largest_before) << ToString(weights);
  }
}

// With nothing held on a closed mesh the equations have every translation
// as a solution: refused, and nothing moves.
TEST(BiLaplacianFairTest, NothingHeldOnAClosedMeshIsSingular) {
  const TriangleMesh sphere = NoisyIcosphere(2, 0.05, 7);
  const std::vector<char> fixed(sphere.num_vertices(), 0);
  for (const auto weights :
       {LaplacianWeights::kCotangent, LaplacianWeights::kUniform}) {
    Eigen::Matrix3Xd y = sphere.positions;
    EXPECT_FALSE(BiLaplacianFair(sphere.triangles, fixed, weights, &y));
    EXPECT_EQ(y, sphere.positions);
  }
}

}  // namespace
}  // namespace willmore
