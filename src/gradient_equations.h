// The static problem as Gauss-Newton on the gradient equations, for Ceres'
// trust-region solvers.
//
// Residuals: r_v = dW/dx_v, three per free vertex.  Jacobian: the rows of
// the paper's linearised operator K (linearized_operator.h), dr_v/dx_u =
// K_vu I_3, that is Equation (1) with its coefficients frozen.  The
// coordinates do not mix, so each coordinate of each vertex is a parameter
// block of its own and the normal equations are three separate n x n
// systems.
//
// Why.  Any residual whose squares sum to W makes a large-residual problem:
// W's minimum is not 0 on most meshes, and the Gauss-Newton model J^T J of
// a sum of angles misses their curvature.  LM on the chord residual
// (willmore_problem.h) therefore converges linearly: 242 iterations on ico4
// reach only W = 1.4e-3.  grad W, by contrast, vanishes at the solution (a
// zero-residual problem), and with J = K the LM step
//
//   (K^2 + mu D^T D) dx = -K grad W
//
// tends, as mu -> 0, to K dx = -grad W: the semi-implicit step of the paper
// with dt = infinity, whose Newton-like convergence takes ico4 to W < 1e-7
// in 8 steps.  The trust region supplies the step control that the
// semi-implicit scheme gets from its adaptive dt.
//
// Ceres' cost is |grad W|^2 / 2, not W.  Two safeguards keep the solve a
// minimisation of W rather than a search for any critical point:
//   - a trial point where W rose above its value at the last accepted point
//     fails to evaluate, which Ceres counts as an unsuccessful step (the
//     trust region shrinks and the step is retried), so W never rises over
//     an accepted step;
//   - W is recomputed from the positions for every report.
//
// One ceres::EvaluationCallback computes W and grad W (the fused loop of
// willmore_energy.h) at every new point, and K when Ceres asks for
// Jacobians; the per-vertex cost functions only copy from it.  The problem
// suits LM and dogleg; the line-search solvers would minimise |grad W|^2,
// which is not what their users ask for, and are refused by Minimize.
#ifndef WILLMORE_GRADIENT_EQUATIONS_H_
#define WILLMORE_GRADIENT_EQUATIONS_H_

#include <ceres/evaluation_callback.h>
#include <ceres/problem.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

// W, grad W and K at the positions Ceres is about to evaluate.
class GradientEquationState : public ceres::EvaluationCallback {
 public:
  GradientEquationState(const WillmoreEnergy& energy,
                        const Eigen::Matrix3Xd* positions);

  void PrepareForEvaluation(bool evaluate_jacobians,
                            bool new_evaluation_point) override;

  // False at a trial point where W rose above the last accepted point's.
  bool acceptable() const { return acceptable_; }
  double W() const { return W_; }
  const Eigen::Matrix3Xd& gradient() const { return gradient_; }
  // K, row-major (row v is the Jacobian of r_v); valid after an evaluation
  // with Jacobians.
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& linearized_operator()
      const {
    return operator_;
  }

 private:
  const WillmoreEnergy& energy_;
  const Eigen::Matrix3Xd* positions_;
  Eigen::Matrix3Xd gradient_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> operator_;
  double W_ = 0;
  bool evaluated_ = false;
  bool acceptable_ = true;
  // W at the last point where Ceres evaluated Jacobians: the start, and
  // every accepted step (Ceres' trust-region minimizer evaluates Jacobians
  // only there).
  double accepted_W_;
};

class GradientEquationProblem {
 public:
  // `positions` must outlive the problem; each of its entries (one
  // coordinate of one free vertex) is a parameter block of size 1.  `fixed`
  // has one entry per vertex; fixed vertices get no residual and no
  // parameter block.
  GradientEquationProblem(const WillmoreEnergy& energy,
                          const std::vector<char>& fixed,
                          Eigen::Matrix3Xd* positions);

  ceres::Problem& problem() { return *problem_; }
  int num_free_vertices() const { return num_free_; }

 private:
  std::unique_ptr<GradientEquationState> state_;
  // Per vertex, the free vertices that share an energy term with it.
  std::vector<std::vector<int>> supports_;
  std::unique_ptr<ceres::Problem> problem_;
  int num_free_ = 0;
};

}  // namespace willmore

#endif  // WILLMORE_GRADIENT_EQUATIONS_H_
