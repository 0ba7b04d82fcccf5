// The paper's semi-implicit step and the explicit (forward Euler) step.
//
// Semi-implicit (Bobenko and Schroeder, Section 4): with K the linearised
// operator at the current positions X (linearized_operator.h),
//
//   (I / dt + K) dX = -grad W(X),   X <- X + dX,
//
// solved on the free vertices only (fixed vertices have dX = 0, so their
// columns drop out).  Forward Euler is X <- X - dt grad W(X).
#ifndef WILLMORE_SEMI_IMPLICIT_H_
#define WILLMORE_SEMI_IMPLICIT_H_

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

class SupernodalCholesky;

enum class SemiImplicitLinearSolver {
  kSparseLu,  // Eigen::SparseLU
  // Eigen::SimplicialLDLT (K is symmetric; see linearized_operator.h); from
  // 20,000 free vertices CHOLMOD's supernodal LL^T where I/dt + K is
  // positive definite.
  kLdlt,
  kBiCgStab,  // Eigen::BiCGSTAB with an incomplete LUT preconditioner
  // Conjugate gradients with a Jacobi preconditioner, the three
  // coordinates at once (I/dt + K is symmetric, and positive definite while
  // 1/dt dominates K's negative part); falls back to kLdlt when it does not
  // converge.
  kConjugateGradient,
};

std::string SemiImplicitLinearSolverName(SemiImplicitLinearSolver solver);
bool ParseSemiImplicitLinearSolver(const std::string& text,
                                   SemiImplicitLinearSolver* solver);

// Conjugate gradients with a Jacobi preconditioner on the three columns of
// b at once (one pass over A serves all three coordinates; two threads for
// large systems), for the symmetric positive definite A stored in full;
// each column to |r| <= tolerance |b|.  False if A is not positive definite
// along a search direction or max_iterations pass.
bool ThreeColumnConjugateGradient(const Eigen::SparseMatrix<double>& A,
                                  const Eigen::MatrixXd& b, double tolerance,
                                  int max_iterations, Eigen::MatrixXd* x);

class SemiImplicitStepper {
 public:
  SemiImplicitStepper(const WillmoreEnergy& energy,
                      const std::vector<char>& fixed,
                      SemiImplicitLinearSolver solver);
  ~SemiImplicitStepper();

  // One semi-implicit step of size dt from `x` into `out`; false if the
  // linear solve failed.  Adds its linear-solve time to *linear_time.
  bool Step(const Eigen::Matrix3Xd& x, double dt, Eigen::Matrix3Xd* out,
            double* linear_time);
  // One forward Euler step.
  void ExplicitStep(const Eigen::Matrix3Xd& x, double dt,
                    Eigen::Matrix3Xd* out);

  // Applied to grad W at x before each step (empty: none): the constrained
  // flow passes the projection onto the constraints' tangent space.
  void set_gradient_filter(
      std::function<void(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd* g)>
          filter) {
    gradient_filter_ = std::move(filter);
  }

 private:
  // Writes I/dt + K(x), restricted to the free vertices, into system_'s
  // fixed pattern.
  void Assemble(const Eigen::Matrix3Xd& x, double dt);

  const WillmoreEnergy& energy_;
  std::function<void(const Eigen::Matrix3Xd&, Eigen::Matrix3Xd*)>
      gradient_filter_;
  std::vector<int> free_index_;  // -1 for fixed vertices
  int num_free_ = 0;
  SemiImplicitLinearSolver solver_;
  // The system matrix, its pattern built once; for every term, the index
  // into its values of each block entry (-1 where a vertex is fixed).
  Eigen::SparseMatrix<double> system_;
  std::vector<int> diamond_slots_;   // 16 per diamond term
  std::vector<int> corner_slots_;    // 9 per corner term
  std::vector<int> diagonal_slots_;  // one per free vertex
  // Factorisations whose symbolic analysis is done once.
  std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<double>>> lu_;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> ldlt_;
  // kLdlt's factorisation of large positive definite systems (CHOLMOD's, in
  // src/supernodal_cholesky.h).
  std::unique_ptr<SupernodalCholesky> supernodal_;
  static constexpr int kSolvesAfterRefusal = 8;
  int supernodal_skips_ = 0;
};

}  // namespace willmore

#endif  // WILLMORE_SEMI_IMPLICIT_H_
