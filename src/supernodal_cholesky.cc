#include "supernodal_cholesky.h"

#include <suitesparse/cholmod.h>

#include <limits>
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
  if (solution == nullptr) {  // out of memory: callers test allFinite()
    return Eigen::MatrixXd::Constant(b.rows(), b.cols(),
                                     std::numeric_limits<double>::quiet_NaN());
  }
  Eigen::MatrixXd x = Eigen::Map<const Eigen::MatrixXd>(
      static_cast<const double*>(solution->x), b.rows(), b.cols());
  cholmod_free_dense(&solution, common_);
  return x;
}

void SupernodalCholesky::ExtractFactor(Eigen::SparseMatrix<double>* lower,
                                       Eigen::VectorXi* permutation) {
  const int n = static_cast<int>(factor_->n);
  // Read from the supernodes themselves: CHOLMOD's own conversion to
  // simplicial columns holds both forms at once (at 655k vertices each is
  // 0.5 GB).  Supernode s spans columns super[s] .. super[s + 1] - 1, its
  // rows are s[pi[s]] .., and its values a column-major block at px[s] of
  // as many rows; column j = super[s] + c holds rows c .. of the block, the
  // diagonal first.  The solves touch every stored entry, so the blocks'
  // zeros above the rows of each column's own pattern go.
  const int* super = static_cast<const int*>(factor_->super);
  const int* first_row = static_cast<const int*>(factor_->pi);
  const int* first_value = static_cast<const int*>(factor_->px);
  const int* rows = static_cast<const int*>(factor_->s);
  const double* values = static_cast<const double*>(factor_->x);
  const int num_supernodes = static_cast<int>(factor_->nsuper);
  auto for_each_entry = [&](auto&& visit) {
    for (int node = 0; node < num_supernodes; ++node) {
      const int height = first_row[node + 1] - first_row[node];
      const int* node_rows = rows + first_row[node];
      for (int c = 0; c < super[node + 1] - super[node]; ++c) {
        const double* column = values + first_value[node] + c * height;
        for (int r = c; r < height; ++r) {
          if (column[r] != 0 || r == c)
            visit(super[node] + c, node_rows[r], column[r]);
        }
      }
    }
  };
  std::vector<int> counts(n + 1, 0);
  for_each_entry([&](int j, int, double) { ++counts[j + 1]; });
  lower->resize(n, n);
  int* outer = lower->outerIndexPtr();
  outer[0] = 0;
  for (int j = 0; j < n; ++j) outer[j + 1] = outer[j] + counts[j + 1];
  lower->resizeNonZeros(outer[n]);
  int* inner = lower->innerIndexPtr();
  double* stored = lower->valuePtr();
  int position = 0;
  for_each_entry([&](int, int row, double value) {
    inner[position] = row;
    stored[position] = value;
    ++position;
  });
  // CHOLMOD's pivot k is row order[k]; ours is the inverse.
  const int* order = static_cast<const int*>(factor_->Perm);
  permutation->resize(n);
  for (int k = 0; k < n; ++k) (*permutation)[order[k]] = k;
  cholmod_free_factor(&factor_, common_);
}

}  // namespace willmore
