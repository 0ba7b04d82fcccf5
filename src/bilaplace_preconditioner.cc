#include "bilaplace_preconditioner.h"

#include <cmath>
#include <thread>

namespace willmore {

BiLaplacePreconditioner::BiLaplacePreconditioner(
    int num_vertices, const std::vector<std::pair<int, int>>& edges,
    const std::vector<int>& free_vertices, double identity, double weight,
    double shift, int num_threads)
    : size_(static_cast<int>(free_vertices.size())), num_threads_(num_threads) {
  std::vector<int> column(num_vertices, -1);
  for (int i = 0; i < size_; ++i) column[free_vertices[i]] = i;
  // L_f: the graph Laplacian, free columns only.
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& [a, b] : edges) {
    for (const auto& [row, other] : {std::pair{a, b}, std::pair{b, a}}) {
      if (column[row] >= 0) entries.emplace_back(row, column[row], 1.0);
      if (column[other] >= 0) entries.emplace_back(row, column[other], -1.0);
    }
  }
  // The free rows and columns of L, plus the shift: A = L_ff + mu I is
  // symmetric positive definite, and A^2 ~ L^T L on the free vertices.
  Eigen::SparseMatrix<double> L(num_vertices, size_);
  L.setFromTriplets(entries.begin(), entries.end());
  std::vector<Eigen::Triplet<double>> square;
  for (int k = 0; k < L.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
      const int row = column[it.row()];
      if (row >= 0)
        square.emplace_back(row, static_cast<int>(it.col()), it.value());
    }
  }
  for (int i = 0; i < size_; ++i) square.emplace_back(i, i, shift);
  a_.resize(size_, size_);
  a_.setFromTriplets(square.begin(), square.end());
  a_ *= weight;
  if (identity != 0) {
    Eigen::SparseMatrix<double> eye(size_, size_);
    eye.setIdentity();
    a_ += identity * eye;
  }
  llt_.compute(a_);
  ok_ = llt_.info() == Eigen::Success;
}

// The variables are y = A x: x = A^{-1} y, and dW/dy = A^{-1} dW/dx (A is
// symmetric).  The Hessian in y is A^{-1} H A^{-1} ~ A^{-1} (A^2 / ...) A^{-1}:
// flat across the spectrum.
Eigen::MatrixXd BiLaplacePreconditioner::ToPreconditioned(
    const Eigen::MatrixXd& x) const {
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
  // The triangular solves are memory-bound and one column at a time: on a
  // large mesh the last column goes to a second thread (2 cores: 1.4x).
  const int threads =
      num_threads_ > 0 ? num_threads_
                       : static_cast<int>(std::thread::hardware_concurrency());
  if (size_ < 20000 || b.cols() < 2 || threads < 2) return llt_.solve(b);
  Eigen::MatrixXd x(b.rows(), b.cols());
  const Eigen::Index last = b.cols() - 1;
  std::thread other([&] { x.col(last) = llt_.solve(b.col(last)); });
  x.leftCols(last) = llt_.solve(b.leftCols(last));
  other.join();
  return x;
}

}  // namespace willmore
