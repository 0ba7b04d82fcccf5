#include "supernodal_cholesky.h"

#include <suitesparse/cholmod.h>

#include <vector>

namespace willmore {
namespace {

// A view of `matrix` as a symmetric CHOLMOD matrix whose upper triangle is
// read (stype 1); nothing is copied.
cholmod_sparse SymmetricView(const Eigen::SparseMatrix<double>& matrix) {
  cholmod_sparse view{};
  view.nrow = static_cast<size_t>(matrix.rows());
  view.ncol = static_cast<size_t>(matrix.cols());
  view.nzmax = static_cast<size_t>(matrix.nonZeros());
  view.p = const_cast<int*>(matrix.outerIndexPtr());
  view.i = const_cast<int*>(matrix.innerIndexPtr());
  view.x = const_cast<double*>(matrix.valuePtr());
  view.stype = 1;
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  return view;
}

}  // namespace

SupernodalCholesky::SupernodalCholesky() : common_(new cholmod_common) {
  cholmod_start(common_);
  common_->supernodal = CHOLMOD_SUPERNODAL;
  common_->print = 0;
  common_->error_handler = nullptr;  // failures are returned, not printed
}

SupernodalCholesky::~SupernodalCholesky() {
  if (factor_ != nullptr) cholmod_free_factor(&factor_, common_);
  cholmod_finish(common_);
  delete common_;
}

void SupernodalCholesky::Analyze(const Eigen::SparseMatrix<double>& matrix) {
  if (factor_ != nullptr) cholmod_free_factor(&factor_, common_);
  cholmod_sparse view = SymmetricView(matrix);
  factor_ = cholmod_analyze(&view, common_);
}

bool SupernodalCholesky::Factorize(const Eigen::SparseMatrix<double>& matrix) {
  if (factor_ == nullptr) return false;
  cholmod_sparse view = SymmetricView(matrix);
  // A matrix that is not positive definite stops at its first bad pivot
  // (factor_->minor < n) with status CHOLMOD_NOT_POSDEF.
  return cholmod_factorize(&view, factor_, common_) &&
         common_->status == CHOLMOD_OK && factor_->minor == factor_->n;
}

Eigen::MatrixXd SupernodalCholesky::Solve(const Eigen::MatrixXd& b) const {
  cholmod_dense rhs{};
  rhs.nrow = static_cast<size_t>(b.rows());
  rhs.ncol = static_cast<size_t>(b.cols());
  rhs.nzmax = rhs.nrow * rhs.ncol;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(b.data());
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* solution = cholmod_solve(CHOLMOD_A, factor_, &rhs, common_);
  Eigen::MatrixXd x = Eigen::Map<const Eigen::MatrixXd>(
      static_cast<const double*>(solution->x), b.rows(), b.cols());
  cholmod_free_dense(&solution, common_);
  return x;
}

void SupernodalCholesky::ExtractFactor(Eigen::SparseMatrix<double>* lower,
                                       Eigen::VectorXi* permutation) {
  // Simplicial, LL^T, packed, columns in order.
  cholmod_change_factor(CHOLMOD_REAL, /*to_ll=*/1, /*to_super=*/0,
                        /*to_packed=*/1, /*to_monotonic=*/1, factor_, common_);
  const int n = static_cast<int>(factor_->n);
  const int* start = static_cast<const int*>(factor_->p);
  const int* row = static_cast<const int*>(factor_->i);
  const double* value = static_cast<const double*>(factor_->x);
  const int* order = static_cast<const int*>(factor_->Perm);
  // The solves touch every stored entry, so the supernodes' zeros go.
  std::vector<int> outer(n + 1, 0);
  std::vector<int> inner;
  std::vector<double> values;
  inner.reserve(start[n]);
  values.reserve(start[n]);
  for (int j = 0; j < n; ++j) {
    for (int p = start[j]; p < start[j + 1]; ++p) {
      if (value[p] == 0 && p != start[j]) continue;
      inner.push_back(row[p]);
      values.push_back(value[p]);
    }
    outer[j + 1] = static_cast<int>(inner.size());
  }
  *lower = Eigen::Map<const Eigen::SparseMatrix<double>>(
      n, n, static_cast<int>(inner.size()), outer.data(), inner.data(),
      values.data());
  // CHOLMOD's pivot k is row order[k]; ours is the inverse.
  permutation->resize(n);
  for (int k = 0; k < n; ++k) (*permutation)[order[k]] = k;
  cholmod_free_factor(&factor_, common_);
}

}  // namespace willmore
