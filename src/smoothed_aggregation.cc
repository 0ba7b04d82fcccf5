#include "smoothed_aggregation.h"

#include <algorithm>
#include <cmath>

namespace willmore {

namespace {

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// Coarsening stops at this many unknowns (then a sparse Cholesky factor), or
// where a level no longer shrinks the problem by a fifth.
constexpr int kCoarsestSize = 400;
constexpr int kMaxLevels = 20;
// Gauss-Seidel sweeps before and after each coarse correction.  On the noisy
// 41k sphere (preconditioned-lbfgs to its target, LBFGS rank 10,
// tools/solver_benchmark) one sweep took 116 iterations, two 62, three 56,
// five 50, in about the same time from three on (the exact factor: 45, 1.3
// times as long); a second smoothing step of the prolongation gained
// nothing.  Under constraints the approximation shows more: with area and
// volume held, three sweeps let the same sphere's minimisation end at an
// edge collapse after 13 iterations (W 16844), where five reached W 142
// after 40, eight 127 and the exact factor 259.
constexpr int kSweeps = 5;

// Vanek, Mandel and Brezina's aggregation: j is strongly connected to i when
// |a_ij| >= theta sqrt(a_ii a_jj).  First the nodes whose strong
// neighbourhood is still free each make an aggregate of it; the nodes left
// join the aggregate they are most strongly connected to; any still left
// (no aggregated neighbour) make aggregates of their free neighbourhoods.
// Returns each node's aggregate and sets *count.
std::vector<int> Aggregate(const RowMajorMatrix& a,
                           const Eigen::VectorXd& diagonal, double theta,
                           int* count) {
  const int n = static_cast<int>(a.rows());
  auto strong = [&](int i, const RowMajorMatrix::InnerIterator& it) {
    return it.col() != i &&
           std::abs(it.value()) >=
               theta * std::sqrt(diagonal[i] * diagonal[it.col()]);
  };
  std::vector<int> aggregate(n, -1);
  int next = 0;
  for (int i = 0; i < n; ++i) {
    if (aggregate[i] >= 0) continue;
    bool free_neighbourhood = true;
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it) {
      if (strong(i, it) && aggregate[it.col()] >= 0) {
        free_neighbourhood = false;
        break;
      }
    }
    if (!free_neighbourhood) continue;
    aggregate[i] = next;
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it) {
      if (strong(i, it)) aggregate[it.col()] = next;
    }
    ++next;
  }
  const std::vector<int> first_pass = aggregate;
  for (int i = 0; i < n; ++i) {
    if (aggregate[i] >= 0) continue;
    double strongest = 0;
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it) {
      if (strong(i, it) && first_pass[it.col()] >= 0 &&
          std::abs(it.value()) > strongest) {
        strongest = std::abs(it.value());
        aggregate[i] = first_pass[it.col()];
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (aggregate[i] >= 0) continue;
    aggregate[i] = next;
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it) {
      if (strong(i, it) && aggregate[it.col()] < 0) aggregate[it.col()] = next;
    }
    ++next;
  }
  *count = next;
  return aggregate;
}

// P = (I - omega D^{-1} A) P0 with P0 the aggregates' indicator vectors and
// omega = 4 / (3 rho), rho >= the spectral radius of D^{-1} A (Gershgorin's
// bound): the smoothing that makes the coarse space fit A's smooth modes.
RowMajorMatrix SmoothedProlongation(const RowMajorMatrix& a,
                                    const Eigen::VectorXd& diagonal,
                                    const std::vector<int>& aggregate,
                                    int num_aggregates) {
  const int n = static_cast<int>(a.rows());
  double rho = 0;
  for (int i = 0; i < n; ++i) {
    double row_sum = 0;
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it)
      row_sum += std::abs(it.value());
    rho = std::max(rho, row_sum / diagonal[i]);
  }
  const double omega = 4 / (3 * rho);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(a.nonZeros() + n);
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, aggregate[i], 1.0);
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it) {
      entries.emplace_back(i, aggregate[it.col()],
                           -omega * it.value() / diagonal[i]);
    }
  }
  RowMajorMatrix p(n, num_aggregates);
  p.setFromTriplets(entries.begin(), entries.end());
  return p;
}

Eigen::VectorXd Diagonal(const RowMajorMatrix& a) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(a.rows());
  for (int i = 0; i < a.outerSize(); ++i) {
    for (RowMajorMatrix::InnerIterator it(a, i); it; ++it) {
      if (it.col() == i) d[i] += it.value();
    }
  }
  return d;
}

// One Gauss-Seidel sweep over the rows of `a`, forward or backward, on three
// vertex-major columns.
void GaussSeidel(const RowMajorMatrix& a, const Eigen::VectorXd& diagonal,
                 const double* b, double* x, bool forward) {
  const int n = static_cast<int>(a.rows());
  const int* start = a.outerIndexPtr();
  const int* column = a.innerIndexPtr();
  const double* value = a.valuePtr();
  for (int k = 0; k < n; ++k) {
    const int i = forward ? k : n - 1 - k;
    double s[3] = {b[3 * i], b[3 * i + 1], b[3 * i + 2]};
    for (int p = start[i]; p < start[i + 1]; ++p) {
      const int j = column[p];
      if (j == i) continue;
      s[0] -= value[p] * x[3 * j];
      s[1] -= value[p] * x[3 * j + 1];
      s[2] -= value[p] * x[3 * j + 2];
    }
    const double inverse = 1 / diagonal[i];
    for (int c = 0; c < 3; ++c) x[3 * i + c] = s[c] * inverse;
  }
}

}  // namespace

SmoothedAggregationMultigrid::SmoothedAggregationMultigrid(
    const Eigen::SparseMatrix<double>& matrix)
    : size_(static_cast<int>(matrix.rows())) {
  RowMajorMatrix a = matrix;
  double theta = 0.08;
  while (a.rows() > kCoarsestSize &&
         static_cast<int>(levels_.size()) < kMaxLevels) {
    Level level;
    level.diagonal = Diagonal(a);
    if ((level.diagonal.array() <= 0).any()) return;
    int num_aggregates = 0;
    const std::vector<int> aggregate =
        Aggregate(a, level.diagonal, theta, &num_aggregates);
    if (num_aggregates > 0.8 * a.rows()) break;
    level.prolongation =
        SmoothedProlongation(a, level.diagonal, aggregate, num_aggregates);
    const RowMajorMatrix product = a * level.prolongation;
    Eigen::SparseMatrix<double> coarse =
        Eigen::SparseMatrix<double>(level.prolongation.transpose()) * product;
    // Symmetric to roundoff; made exactly so, which B's symmetry needs.
    coarse = 0.5 * (coarse + Eigen::SparseMatrix<double>(coarse.transpose()));
    level.a = std::move(a);
    levels_.push_back(std::move(level));
    a = coarse;
    theta *= 0.5;
  }
  coarsest_ = a;
  coarsest_factor_.compute(coarsest_);
  ok_ = coarsest_factor_.info() == Eigen::Success;
  residual_.resize(levels_.size());
  coarse_rhs_.resize(levels_.size() + 1);
  correction_.resize(levels_.size() + 1);
  correction_[0].resize(3 * static_cast<size_t>(size_));
  for (size_t l = 0; l < levels_.size(); ++l) {
    residual_[l].resize(3 * levels_[l].a.rows());
    coarse_rhs_[l + 1].resize(3 * levels_[l].prolongation.cols());
    correction_[l + 1].resize(3 * levels_[l].prolongation.cols());
  }
}

long long SmoothedAggregationMultigrid::stored_nonzeros() const {
  long long count = coarsest_.nonZeros();
  for (const Level& level : levels_)
    count += level.a.nonZeros() + level.prolongation.nonZeros();
  return count;
}

void SmoothedAggregationMultigrid::Cycle(size_t l, const double* b,
                                         double* x) const {
  if (l == levels_.size()) {
    const int n = static_cast<int>(coarsest_.rows());
    using Block = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
    Eigen::Map<Block>(x, n, 3) = coarsest_factor_.solve(
        Eigen::MatrixXd(Eigen::Map<const Block>(b, n, 3)));
    return;
  }
  const Level& level = levels_[l];
  const int n = static_cast<int>(level.a.rows());
  std::fill(x, x + 3 * n, 0.0);
  for (int k = 0; k < kSweeps; ++k)
    GaussSeidel(level.a, level.diagonal, b, x, /*forward=*/true);
  // r = b - A x, restricted: b_c = P^T r.
  double* r = residual_[l].data();
  const int* start = level.a.outerIndexPtr();
  const int* column = level.a.innerIndexPtr();
  const double* value = level.a.valuePtr();
  for (int i = 0; i < n; ++i) {
    double s[3] = {b[3 * i], b[3 * i + 1], b[3 * i + 2]};
    for (int p = start[i]; p < start[i + 1]; ++p) {
      const double* known = x + 3 * column[p];
      s[0] -= value[p] * known[0];
      s[1] -= value[p] * known[1];
      s[2] -= value[p] * known[2];
    }
    for (int c = 0; c < 3; ++c) r[3 * i + c] = s[c];
  }
  const RowMajorMatrix& p = level.prolongation;
  std::vector<double>& coarse_b = coarse_rhs_[l + 1];
  std::fill(coarse_b.begin(), coarse_b.end(), 0.0);
  for (int i = 0; i < n; ++i) {
    for (RowMajorMatrix::InnerIterator it(p, i); it; ++it) {
      double* target = coarse_b.data() + 3 * it.col();
      for (int c = 0; c < 3; ++c) target[c] += it.value() * r[3 * i + c];
    }
  }
  double* coarse_x = correction_[l + 1].data();
  Cycle(l + 1, coarse_b.data(), coarse_x);
  for (int i = 0; i < n; ++i) {
    for (RowMajorMatrix::InnerIterator it(p, i); it; ++it) {
      const double* source = coarse_x + 3 * it.col();
      for (int c = 0; c < 3; ++c) x[3 * i + c] += it.value() * source[c];
    }
  }
  for (int k = 0; k < kSweeps; ++k)
    GaussSeidel(level.a, level.diagonal, b, x, /*forward=*/false);
}

void SmoothedAggregationMultigrid::ApplyVertexMajor(double* b) const {
  std::vector<double>& x = correction_[0];
  Cycle(0, b, x.data());
  std::copy(x.begin(), x.end(), b);
}

}  // namespace willmore
