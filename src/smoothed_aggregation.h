// A smoothed-aggregation algebraic multigrid V-cycle (Vanek, Mandel and
// Brezina, "Algebraic multigrid by smoothed aggregation for second and
// fourth order elliptic problems", Computing 56, 1996) for the symmetric
// positive definite matrices of the bi-Laplace preconditioner: the shifted
// graph Laplacian of a mesh.
//
// Why, in place of its sparse Cholesky factor on large meshes: the factor
// fills in like n log n and its factorisation grows faster than n (at 655k
// vertices 38.9 M nonzeros, 0.47 GB, and 15-17 s of the default minimize's
// 22 s set-up), while the hierarchy's memory and set-up are linear in n.
// The preconditioned minimisation needs no exact inverse: any fixed
// symmetric positive definite B ~ A^{-1} is a change of variables x = B y,
// and one V-cycle is such a B, spectrally equivalent to A^{-1} with a
// constant independent of the mesh size.
//
// Each level l holds A_l, the prolongation P_l (the aggregates' indicator
// vectors smoothed by one damped Jacobi step, (I - omega D^{-1} A_l) P0) and
// A_{l+1} = P_l^T A_l P_l (Galerkin), down to a few hundred unknowns, which
// are factorised.  The cycle smooths with a forward Gauss-Seidel sweep
// before the coarse correction and a backward one after, so that B is
// symmetric, and it is positive definite since Gauss-Seidel converges on a
// symmetric positive definite matrix.  Vectors are three columns stored
// vertex by vertex (x y z), as the preconditioner's solves take them.
// Internal.
#ifndef WILLMORE_SMOOTHED_AGGREGATION_H_
#define WILLMORE_SMOOTHED_AGGREGATION_H_

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

namespace willmore {

class SmoothedAggregationMultigrid {
 public:
  // `matrix`: symmetric positive definite, both triangles stored.
  explicit SmoothedAggregationMultigrid(
      const Eigen::SparseMatrix<double>& matrix);

  bool ok() const { return ok_; }
  int size() const { return size_; }
  int num_levels() const { return static_cast<int>(levels_.size()) + 1; }
  // Nonzeros of every level's matrix and prolongation, and of the coarsest
  // factor: the hierarchy's memory is about 12 bytes each.
  long long stored_nonzeros() const;

  // b <- B b, one V-cycle from zero, for three columns stored vertex by
  // vertex (size() rows).
  void ApplyVertexMajor(double* b) const;

 private:
  using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  struct Level {
    RowMajorMatrix a;          // A_l
    Eigen::VectorXd diagonal;  // its diagonal
    RowMajorMatrix
        prolongation;  // P_l: rows of this level, columns of the next
  };
  // x from b on level `l` (the coarsest when l == levels_.size()); x and b
  // are vertex-major with three columns; x is overwritten.
  void Cycle(size_t l, const double* b, double* x) const;

  int size_ = 0;
  bool ok_ = false;
  std::vector<Level> levels_;
  Eigen::SparseMatrix<double> coarsest_;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> coarsest_factor_;
  // Work vectors of each level: the residual, and the right-hand side and
  // the solution it hands the next level (correction_[0]: the cycle's own).
  mutable std::vector<std::vector<double>> residual_, coarse_rhs_, correction_;
};

}  // namespace willmore

#endif  // WILLMORE_SMOOTHED_AGGREGATION_H_
