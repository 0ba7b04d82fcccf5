// The baseline smoothers of the denoising benchmark, on a flat grid whose
// truth is the plane z = 0.
#include "willmore/classical_smoothing.h"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace willmore
