#include "gradient_equations.h"

#include <ceres/cost_function.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "willmore/linearized_operator.h"

namespace willmore {
namespace {

// One coordinate c of r_v = dW/dx_v, over coordinate c of the vertices of
// `support` (free vertices, ascending, v among them): since dr_v/dx_u =
// K_vu I_3, the three coordinates never mix, and one-coordinate parameter
// blocks let the normal equations fall apart into three n x n systems
// instead of one 3n x 3n system with 3 x 3 blocks (in theory 9 times fewer
// flops; measured on ico4 a third of the linear-solve time, docs/solvers.md).
class VertexGradientCost : public ceres::CostFunction {
 public:
  VertexGradientCost(const GradientEquationState* state, int vertex,
                     int coordinate, const std::vector<int>* support)
      : state_(state),
        vertex_(vertex),
        coordinate_(coordinate),
        support_(support) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(support_->size(), 1);
  }

  bool Evaluate(double const* const* /*parameters*/, double* residuals,
                double** jacobians) const override {
    if (!state_->acceptable()) return false;
    residuals[0] = state_->gradient()(coordinate_, vertex_);
    if (jacobians == nullptr) return true;
    const std::vector<int>& support = *support_;
    for (size_t b = 0; b < support.size(); ++b) {
      if (jacobians[b] != nullptr) jacobians[b][0] = 0;
    }
    // Row v of K against the support, both ascending.
    const auto& K = state_->linearized_operator();
    size_t b = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(
             K, vertex_);
         it; ++it) {
      while (b < support.size() && support[b] < it.col()) ++b;
      if (b == support.size()) break;
      if (support[b] == it.col() && jacobians[b] != nullptr)
        jacobians[b][0] = it.value();
    }
    return true;
  }

 private:
  const GradientEquationState* state_;
  int vertex_;
  int coordinate_;
  const std::vector<int>* support_;
};

}  // namespace

GradientEquationState::GradientEquationState(const WillmoreEnergy& energy,
                                             const Eigen::Matrix3Xd* positions)
    : energy_(energy),
      positions_(positions),
      accepted_W_(std::numeric_limits<double>::infinity()) {}

void GradientEquationState::PrepareForEvaluation(bool evaluate_jacobians,
                                                 bool new_evaluation_point) {
  if (new_evaluation_point || !evaluated_) {
    W_ = energy_.Evaluate(*positions_, &gradient_);
    evaluated_ = true;
  }
  if (evaluate_jacobians) {
    operator_ = LinearizedOperator(energy_, *positions_);
    accepted_W_ = W_;
    acceptable_ = std::isfinite(W_);
  } else {
    acceptable_ = std::isfinite(W_) && W_ <= accepted_W_;
  }
}

GradientEquationProblem::GradientEquationProblem(const WillmoreEnergy& energy,
                                                 const std::vector<char>& fixed,
                                                 Eigen::Matrix3Xd* positions)
    : state_(std::make_unique<GradientEquationState>(energy, positions)) {
  ceres::Problem::Options options;
  options.evaluation_callback = state_.get();
  options.enable_fast_removal = false;
  problem_ = std::make_unique<ceres::Problem>(options);

  // The support of r_v: the free vertices that share an energy term with v.
  const int n = static_cast<int>(positions->cols());
  supports_ = TermNeighbourhoods(energy);
  for (int v = 0; v < n; ++v) {
    std::vector<int>& s = supports_[v];
    if (fixed[v]) {
      s.clear();
      continue;
    }
    s.erase(std::remove_if(s.begin(), s.end(), [&](int u) { return fixed[u]; }),
            s.end());
  }
  for (int v = 0; v < n; ++v) {
    const std::vector<int>& s = supports_[v];
    if (s.empty()) continue;
    for (int c = 0; c < 3; ++c) {
      std::vector<double*> blocks;
      for (int u : s) blocks.push_back(&(*positions)(c, u));
      problem_->AddResidualBlock(
          new VertexGradientCost(state_.get(), v, c, &supports_[v]), nullptr,
          blocks);
    }
    ++num_free_;
  }
}

}  // namespace willmore
