#include "bilaplace_preconditioner.h"

#include <glog/logging.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "smoothed_aggregation.h"
#include "supernodal_cholesky.h"
#include "willmore/errors.h"
#include "willmore/solver_options.h"

namespace willmore {

namespace {

// L_ff + shift I: the free rows and columns of the graph Laplacian (degree
// minus adjacency) of `edges`, plus the shift, so that it is symmetric
// positive definite.  Built in a function of its own so that its triplets
// are gone before the factorisation: at 655k vertices the former assembly's
// temporaries (0.36 GB) lived through it, the set-up's peak of memory.
Eigen::SparseMatrix<double> ShiftedFreeLaplacian(
    int num_vertices, const std::vector<std::pair<int, int>>& edges,
    const std::vector<int>& free_vertices, double shift) {
  const int size = static_cast<int>(free_vertices.size());
  std::vector<int> column(num_vertices, -1);
  for (int i = 0; i < size; ++i) column[free_vertices[i]] = i;
  // Each edge with a free end adds its degree and adjacency entries.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * edges.size() + size);
  for (const auto& [a, b] : edges) {
    for (const auto& [row, other] : {std::pair{a, b}, std::pair{b, a}}) {
      if (column[row] < 0) continue;
      entries.emplace_back(column[row], column[row], 1.0);
      if (column[other] >= 0)
        entries.emplace_back(column[row], column[other], -1.0);
    }
  }
  for (int i = 0; i < size; ++i) entries.emplace_back(i, i, shift);
  Eigen::SparseMatrix<double> a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

}  // namespace

BiLaplacePreconditioner::BiLaplacePreconditioner(
    int num_vertices, const std::vector<std::pair<int, int>>& edges,
    const std::vector<int>& free_vertices, double identity, double weight,
    double shift, int multigrid_from_unknowns)
    : size_(static_cast<int>(free_vertices.size())),
      a_(ShiftedFreeLaplacian(num_vertices, edges, free_vertices, shift)) {
  a_ *= weight;
  if (identity != 0) {
    Eigen::SparseMatrix<double> eye(size_, size_);
    eye.setIdentity();
    a_ += identity * eye;
  }
  if (size_ >= multigrid_from_unknowns) {
    multigrid_ = std::make_unique<SmoothedAggregationMultigrid>(a_);
    ok_ = multigrid_->ok();
    // The hierarchy's finest level holds A; nothing here needs it again.
    a_ = Eigen::SparseMatrix<double>();
    return;
  }
  Factorize();
}

BiLaplacePreconditioner::~BiLaplacePreconditioner() = default;

// From kSupernodalFromUnknowns variables, CHOLMOD's supernodal
// factorisation, converted to simplicial columns for the vertex-major solves
// (supernodal_cholesky.h: the set-up at 655k vertices 22 s against 83 s);
// below, Eigen's SimplicialLLT under AMD.  Both take milliseconds there, and
// Eigen's keeps the small meshes' results to the bit: a minimisation that
// degenerates its triangles (bob_small, the elephant) ends where its
// roundoff takes it, and CHOLMOD's took `minimize` on bob_small to W 43.69 at
// the collapse guard instead of 42.59 (docs/solvers.md).
void BiLaplacePreconditioner::Factorize() {
  if (size_ < kSupernodalFromUnknowns) {
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(a_);
    ok_ = llt.info() == Eigen::Success;
    if (!ok_) return;
    factor_ = llt.matrixL();
    permutation_ = llt.permutationP().indices();
    return;
  }
  SupernodalCholesky cholesky;
  cholesky.Analyze(a_);
  ok_ = cholesky.Factorize(a_);
  if (ok_) cholesky.ExtractFactor(&factor_, &permutation_);
}

void BiLaplacePreconditioner::SolveVertexMajor(double* b) const {
  if (multigrid_) {
    multigrid_->ApplyVertexMajor(b);
    return;
  }
  const int n = size_;
  std::vector<double> permuted(3 * static_cast<size_t>(n));
  double* c = permuted.data();
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) c[3 * permutation_[i] + k] = b[3 * i + k];
  }
  const int* start = factor_.outerIndexPtr();
  const int* row = factor_.innerIndexPtr();
  const double* value = factor_.valuePtr();
  // L y = c, column by column; the diagonal is each column's first entry.
  for (int j = 0; j < n; ++j) {
    const double inverse = 1.0 / value[start[j]];
    const double y[3] = {c[3 * j] * inverse, c[3 * j + 1] * inverse,
                         c[3 * j + 2] * inverse};
    c[3 * j] = y[0];
    c[3 * j + 1] = y[1];
    c[3 * j + 2] = y[2];
    for (int p = start[j] + 1; p < start[j + 1]; ++p) {
      double* target = c + 3 * row[p];
      target[0] -= value[p] * y[0];
      target[1] -= value[p] * y[1];
      target[2] -= value[p] * y[2];
    }
  }
  // L^T z = y.
  for (int j = n - 1; j >= 0; --j) {
    double z[3] = {c[3 * j], c[3 * j + 1], c[3 * j + 2]};
    for (int p = start[j] + 1; p < start[j + 1]; ++p) {
      const double* known = c + 3 * row[p];
      z[0] -= value[p] * known[0];
      z[1] -= value[p] * known[1];
      z[2] -= value[p] * known[2];
    }
    const double inverse = 1.0 / value[start[j]];
    for (int k = 0; k < 3; ++k) c[3 * j + k] = z[k] * inverse;
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) b[3 * i + k] = c[3 * permutation_[i] + k];
  }
}

void BiLaplacePreconditioner::MultiplyVertexMajor(const double* x,
                                                  double* y) const {
  CHECK(!multigrid_) << "MultiplyVertexMajor needs the exact factor";
  // a_ is symmetric: row i's entries are column i's.
  for (int i = 0; i < size_; ++i) {
    double sum[3] = {0, 0, 0};
    for (Eigen::SparseMatrix<double>::InnerIterator it(a_, i); it; ++it) {
      const double* source = x + 3 * it.row();
      sum[0] += it.value() * source[0];
      sum[1] += it.value() * source[1];
      sum[2] += it.value() * source[2];
    }
    for (int k = 0; k < 3; ++k) y[3 * i + k] = sum[k];
  }
}

// The variables are y = A x: x = A^{-1} y, and dW/dy = A^{-1} dW/dx (A is
// symmetric).  The Hessian in y is A^{-1} H A^{-1} ~ A^{-1} (A^2 / ...) A^{-1}:
// flat across the spectrum.
Eigen::MatrixXd BiLaplacePreconditioner::ToPreconditioned(
    const Eigen::MatrixXd& x) const {
  // y = B^{-1} x has no cheap form: the minimisation starts from y = 0 at
  // an origin instead (bilaplace_preconditioner.h).
  CHECK(!multigrid_) << "ToPreconditioned needs the exact factor";
  return a_ * x;
}

Eigen::MatrixXd BiLaplacePreconditioner::FromPreconditioned(
    const Eigen::MatrixXd& y) const {
  return Solve(y);
}

Eigen::MatrixXd BiLaplacePreconditioner::GradientToPreconditioned(
    const Eigen::MatrixXd& g) const {
  return Solve(g);
}

Eigen::MatrixXd BiLaplacePreconditioner::Solve(const Eigen::MatrixXd& b) const {
  // Three columns at a time, vertex-major; a short last block is padded.
  Eigen::MatrixXd x(b.rows(), b.cols());
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows(b.rows(), 3);
  for (Eigen::Index first = 0; first < b.cols(); first += 3) {
    const Eigen::Index count = std::min<Eigen::Index>(3, b.cols() - first);
    rows.setZero();
    rows.leftCols(count) = b.middleCols(first, count);
    SolveVertexMajor(rows.data());
    x.middleCols(first, count) = rows.leftCols(count);
  }
  return x;
}

std::unique_ptr<BiLaplacePreconditioner> MinimisationPreconditioner(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xd& positions,
    const std::vector<int>& free_vertices, double shift,
    int multigrid_from_unknowns) {
  auto preconditioner = std::make_unique<BiLaplacePreconditioner>(
      static_cast<int>(positions.cols()), DiamondEdges(energy), free_vertices,
      /*identity=*/0,
      /*weight=*/1 /
          std::sqrt(MeanInteriorEdgeLengthSquared(energy, positions)),
      shift, multigrid_from_unknowns);
  if (!preconditioner->ok())
    throw SolverError("the bi-Laplace preconditioner is singular");
  return preconditioner;
}

}  // namespace willmore
