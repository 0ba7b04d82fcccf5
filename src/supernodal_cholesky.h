// CHOLMOD's supernodal sparse Cholesky factorisation (SuiteSparse), on the
// BLAS the build links ahead of Ceres (OpenBLAS: CMakeLists.txt).
//
// For the large symmetric systems of the project, where Eigen's simplicial
// factorisations (one column at a time, under AMD) grow like n^1.6-1.9: the
// supernodal factorisation runs on dense BLAS-3 blocks, and CHOLMOD's
// default order tries METIS where AMD fills in much.  Measured on the
// icospheres' Laplacians (docs/solvers.md): 0.37 s against Eigen's
// 0.54-0.74 s at 41k vertices, 1.7-2.0 s against 9.0-9.4 s at 164k,
// 14.7 s against 82.5 s at 655k.  Internal: CHOLMOD's types stay here.
#ifndef WILLMORE_SUPERNODAL_CHOLESKY_H_
#define WILLMORE_SUPERNODAL_CHOLESKY_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>

struct cholmod_common_struct;
struct cholmod_factor_struct;

namespace willmore {

// From this many unknowns the project's sparse Cholesky factorisations are
// CHOLMOD's; below, Eigen's, which take milliseconds there too and keep the
// small meshes' results to the bit.
constexpr int kSupernodalFromUnknowns = 20000;

class SupernodalCholesky {
 public:
  SupernodalCholesky();
  ~SupernodalCholesky();
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;

  // Orders and analyses the pattern of the symmetric `matrix` (compressed,
  // column-major; its upper triangle is read), once for every matrix of
  // that pattern.
  void Analyze(const Eigen::SparseMatrix<double>& matrix);
  // The numeric factorisation P A P^T = L L^T of a matrix with the analysed
  // pattern; false if it is not positive definite.
  bool Factorize(const Eigen::SparseMatrix<double>& matrix);
  // A^{-1} b after a successful Factorize (NaN where CHOLMOD cannot solve).
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;
  // The factor as simplicial columns (each column's diagonal first, the
  // supernodes' explicit zeros dropped) and `permutation` with
  // (P b)[permutation[i]] = b[i].  The factorisation is spent: Factorize
  // again before the next Solve.
  void ExtractFactor(Eigen::SparseMatrix<double>* lower,
                     Eigen::VectorXi* permutation);

 private:
  cholmod_common_struct* common_;
  cholmod_factor_struct* factor_ = nullptr;
};

}  // namespace willmore

#endif  // WILLMORE_SUPERNODAL_CHOLESKY_H_
