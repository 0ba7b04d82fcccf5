// A change of variables that preconditions first-order methods on W, and
// the metric of a fast denoising flow.
//
// On a fine noisy mesh the Hessian of W behaves like the bi-Laplacian: a
// bump of height e and width w costs about (e / w^2)^2 w^2, so its
// stiffness grows like 1 / w^2 from the smooth modes to the noise, and plain
// gradient methods take as many steps as that spread demands (776 NCG
// iterations on the noisy 41k sphere).  With L the graph Laplacian of the
// mesh (degree minus adjacency) restricted to the free vertices,
//
//   A = identity I + weight (L + shift I)
//
// is symmetric positive definite, A^2 spans the bi-Laplacian's spread, and
// in the variables y = A x (x = A^{-1} y, dW/dy = A^{-1} dW/dx) W's Hessian
// A^{-1} H A^{-1} is much flatter.  A is factorised once (sparse Cholesky);
// each use costs a triangular solve pair.  The same A serves all three
// coordinates.  Two settings:
//
//   minimisation (preconditioned-lbfgs, -ncg): identity 0, weight 1 / h
//     (h the mean edge length), shift 1e-4 to keep A definite along the
//     translations, which L does not see: flat on every mode;
//   denoising flow (preconditioned-gradient): identity 1, weight kappa,
//     shift 0, so that X <- X - dt A^{-2} grad W is the L^2 Willmore flow on
//     the smooth modes (kappa lambda_L << 1) and a bi-Laplace-preconditioned
//     one on the noise.  (With identity 0 the smooth modes move as fast as
//     the noise and a surface held at a few small loops inflates: the bunny
//     grew from 0.156 to 0.275 across in 100 steps.)
#ifndef WILLMORE_BILAPLACE_PRECONDITIONER_H_
#define WILLMORE_BILAPLACE_PRECONDITIONER_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

class SmoothedAggregationMultigrid;

// From this many free vertices the preconditioned minimisation's A^{-1} is a
// multigrid V-cycle instead of the exact factor.  Measured (2026-12-18,
// docs/solvers.md): the noisy 41k sphere to its target in 4.1 s where the
// factor took 4.4-4.7 s; at 655k vertices the set-up in 5.5 s against 22 s
// and the peak resident set 1.15 GB against 1.63 GB.  Below, the factor, which
// keeps the small meshes' results to the bit.
inline constexpr int kMultigridFromUnknowns = 20000;

class BiLaplacePreconditioner {
 public:
  // The graph is given by its undirected `edges` (each once); the
  // variables are the vertices of `free_vertices`, in order.
  // From `multigrid_from_unknowns` free vertices on, A^{-1} is
  // replaced by one smoothed-aggregation V-cycle B (smoothed_aggregation.h),
  // a fixed symmetric positive definite approximation.  B^{-1} has no cheap
  // form, so the variables are then y with x = x_0 + B y, from y = 0 at
  // the start x_0: ToPreconditioned and MultiplyVertexMajor are refused
  // (A would not be the inverse of SolveVertexMajor's B; Newton's metric
  // keeps the factor), and FromPreconditioned gives B y.
  BiLaplacePreconditioner(int num_vertices,
                          const std::vector<std::pair<int, int>>& edges,
                          const std::vector<int>& free_vertices,
                          double identity, double weight, double shift,
                          int multigrid_from_unknowns = kNever);
  static constexpr int kNever = std::numeric_limits<int>::max();
  ~BiLaplacePreconditioner();

  bool ok() const { return ok_; }
  bool uses_multigrid() const { return multigrid_ != nullptr; }
  int size() const { return size_; }
  // y = A x and back, column by column (one column per coordinate).
  Eigen::MatrixXd ToPreconditioned(const Eigen::MatrixXd& x) const;
  Eigen::MatrixXd FromPreconditioned(const Eigen::MatrixXd& y) const;
  // The gradient in y from the gradient in x: A^{-1} g.
  Eigen::MatrixXd GradientToPreconditioned(const Eigen::MatrixXd& g) const;

  // A^{-1} b and A b for b of size() rows and three columns stored row by
  // row (vertex by vertex, x y z; Newton's vectors), in place.  The solve
  // takes the three columns in one pass over the Cholesky factor, where a
  // column-major solve makes three: the noisy 41k sphere's
  // preconditioned-lbfgs in 4.8 s instead of 7.3 s on one thread, and in
  // 4.4 s on one against 5.3 s with the columns split between two.
  void SolveVertexMajor(double* b) const;
  void MultiplyVertexMajor(const double* x, double* y) const;

 private:
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;
  void Factorize();  // sets factor_, permutation_ and ok_ from a_

  int size_ = 0;
  bool ok_ = false;
  Eigen::SparseMatrix<double> a_;
  // The factor: P A P^T = L L^T, with L lower triangular (by columns) and
  // (P b)[permutation_[i]] = b[i].
  Eigen::SparseMatrix<double> factor_;
  Eigen::VectorXi permutation_;
  std::unique_ptr<SmoothedAggregationMultigrid> multigrid_;
};

// The minimisation setting over `free_vertices` (identity 0, weight 1 / h
// with h the mean interior edge length at `positions`, `shift`), as the
// preconditioned solvers and Newton's method use it; throws SolverError
// (errors.h) if it is singular.
std::unique_ptr<BiLaplacePreconditioner> MinimisationPreconditioner(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xd& positions,
    const std::vector<int>& free_vertices, double shift,
    int multigrid_from_unknowns = BiLaplacePreconditioner::kNever);

}  // namespace willmore

#endif  // WILLMORE_BILAPLACE_PRECONDITIONER_H_
