// The Willmore energy as a ceres::Problem.
//
// One residual block per energy term (diamond_costs.h, corner_costs.h) that
// touches a free vertex, weighted by the number of its counted endpoints
// through a ScaledLoss; one 3-block per vertex, pointing straight into the
// positions matrix; fixed vertices held with SetParameterBlockConstant.  The
// Problem's cost plus constant() is W (to within the chord loss's guard,
// chord_loss.h).
//
// A closed mesh with nothing held keeps the Moebius null space of the
// energy (translations, rotations, scalings, inversions): the trust-region
// solvers' damping copes with it, so nothing is pinned.  Pin vertices by
// marking them fixed if a unique solution is wanted.
//
// For backward Euler, AddProximalTerms adds |x - x_t|^2 / (2 dt) per free
// vertex with x_t and dt read through pointers, so that one Problem serves a
// whole flow.
#ifndef WILLMORE_WILLMORE_PROBLEM_H_
#define WILLMORE_WILLMORE_PROBLEM_H_

#include <ceres/problem.h>

#include <memory>
#include <string>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

class ChordLoss;  // chord_loss.h (internal)

enum class ResidualForm {
  kScalar,  // r = sqrt(2 beta): the paper's scalar form
  kChord,   // r = Q + 1 with ChordLoss: smooth at beta = 0
  // r_v = grad_v W with Jacobian K: the static trust-region solves only,
  // through GradientEquationProblem (gradient_equations.h), not this class.
  kGradient,
};

std::string ResidualFormName(ResidualForm form);
bool ParseResidualForm(const std::string& text, ResidualForm* form);

class WillmoreProblem {
 public:
  // `positions` must outlive the problem; its columns are the parameter
  // blocks.  `fixed` has one entry per vertex.
  WillmoreProblem(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                  ResidualForm form, Eigen::Matrix3Xd* positions);
  ~WillmoreProblem();

  ceres::Problem& problem() { return *problem_; }
  // W = problem cost + constant().
  double constant() const { return constant_; }
  int num_free_vertices() const { return num_free_; }

  // Adds (x_v - target_v) / sqrt(*dt) for every free vertex v.
  void AddProximalTerms(const Eigen::Matrix3Xd* target, const double* dt);

 private:
  std::unique_ptr<ceres::Problem> problem_;
  std::unique_ptr<ChordLoss> chord_loss_;
  std::vector<std::unique_ptr<ceres::LossFunction>> weight_losses_;
  Eigen::Matrix3Xd* positions_;
  std::vector<char> fixed_;
  double constant_ = 0;
  int num_free_ = 0;
};

}  // namespace willmore

#endif  // WILLMORE_WILLMORE_PROBLEM_H_
