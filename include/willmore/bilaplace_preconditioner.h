// A change of variables that preconditions first-order methods on W.
//
// On a fine noisy mesh the Hessian of W behaves like the bi-Laplacian:
// a bump of height e and width w costs about (e / w^2)^2 w^2, so its
// stiffness grows like 1 / w^2 from the smooth modes to the noise.  Plain
// gradient methods then take as many steps as that spread demands (776
// NCG iterations on the noisy 41k sphere).  With the graph Laplacian L of
// the mesh (degree minus adjacency) and the squared mean edge length h^2,
//
//   P = (L_f^T L_f) / h^2 + mu I,      L_f = L restricted to free columns,
//
// is symmetric positive definite and matches that spread; in the variables
// y = R^T x (P = R R^T, sparse Cholesky with a fill-reducing permutation)
// W's Hessian is close to a multiple of the identity on the noise, and
// LBFGS or nonlinear CG on y converge in far fewer steps.  mu (in units of
// 1 / h^2) keeps P definite along the rigid motions, which L does not see.
// The same P serves all three coordinates.
#ifndef WILLMORE_BILAPLACE_PRECONDITIONER_H_
#define WILLMORE_BILAPLACE_PRECONDITIONER_H_

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <utility>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

// Every edge of the energy's diamonds (interior edges and the rims of their
// two triangles), once: the graph of the preconditioner.
std::vector<std::pair<int, int>> DiamondEdges(const WillmoreEnergy& energy);

class BiLaplacePreconditioner {
 public:
  // The graph is given by its undirected `edges` (each once); the
  // variables are the vertices of `free_vertices`, in order.
  BiLaplacePreconditioner(int num_vertices,
                          const std::vector<std::pair<int, int>>& edges,
                          const std::vector<int>& free_vertices,
                          double mean_edge_length_squared,
                          double relative_shift, int num_threads = 0);

  bool ok() const { return ok_; }
  int size() const { return size_; }
  // y = R^T x and back, column by column (one column per coordinate).
  Eigen::MatrixXd ToPreconditioned(const Eigen::MatrixXd& x) const;
  Eigen::MatrixXd FromPreconditioned(const Eigen::MatrixXd& y) const;
  // The gradient in y from the gradient in x: R^{-1} g.
  Eigen::MatrixXd GradientToPreconditioned(const Eigen::MatrixXd& g) const;

 private:
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;

  int size_ = 0;
  int num_threads_ = 0;  // 0: the hardware's
  bool ok_ = false;
  Eigen::SparseMatrix<double> a_;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt_;
};

}  // namespace willmore

#endif  // WILLMORE_BILAPLACE_PRECONDITIONER_H_
