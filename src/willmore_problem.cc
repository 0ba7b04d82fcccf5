#include "willmore/willmore_problem.h"

#include <glog/logging.h>

#include "chord_loss.h"
#include "corner_costs.h"
#include "diamond_costs.h"
#include "proximal_cost.h"
#include "willmore/corner_angle.h"

namespace willmore {

std::string ResidualFormName(ResidualForm form) {
  switch (form) {
    case ResidualForm::kScalar:
      return "scalar";
    case ResidualForm::kChord:
      return "chord";
    case ResidualForm::kGradient:
      return "gradient";
  }
  return "?";
}

bool ParseResidualForm(const std::string& text, ResidualForm* form) {
  if (text == "scalar") {
    *form = ResidualForm::kScalar;
  } else if (text == "chord") {
    *form = ResidualForm::kChord;
  } else if (text == "gradient") {
    *form = ResidualForm::kGradient;
  } else {
    return false;
  }
  return true;
}

namespace {

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options options;
  // The two weighted losses are shared by all blocks and owned here.
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  // No block is ever removed.
  options.enable_fast_removal = false;
  return options;
}

}  // namespace

WillmoreProblem::WillmoreProblem(const WillmoreEnergy& energy,
                                 const std::vector<char>& fixed,
                                 ResidualForm form, Eigen::Matrix3Xd* positions)
    : problem_(std::make_unique<ceres::Problem>(ProblemOptions())),
      chord_loss_(std::make_unique<ChordLoss>()),
      positions_(positions),
      fixed_(fixed) {
  CHECK(form != ResidualForm::kGradient)
      << "the gradient residual is a GradientEquationProblem";
  ceres::LossFunction* base =
      form == ResidualForm::kChord ? chord_loss_.get() : nullptr;
  // Weights are the number of counted endpoints: 1 or 2.
  ceres::LossFunction* weighted[3] = {nullptr, nullptr, nullptr};
  for (int w = 1; w <= 2; ++w) {
    weight_losses_.push_back(std::make_unique<ceres::ScaledLoss>(
        base, w, ceres::DO_NOT_TAKE_OWNERSHIP));
    weighted[w] = weight_losses_.back().get();
  }
  auto block = [&](int v) { return positions->col(v).data(); };
  const Eigen::Matrix3Xd& x = *positions;

  constant_ = -2 * M_PI * energy.num_counted_slots();
  for (const DiamondTerm& term : energy.diamond_terms()) {
    const std::array<int, 4>& c = term.diamond.cycle;
    if (fixed[c[0]] && fixed[c[1]] && fixed[c[2]] && fixed[c[3]]) {
      constant_ += term.weight * DiamondAngle(x.col(c[0]), x.col(c[1]),
                                              x.col(c[2]), x.col(c[3]));
      continue;
    }
    ceres::CostFunction* cost =
        form == ResidualForm::kChord
            ? static_cast<ceres::CostFunction*>(new DiamondChordCost())
            : new DiamondScalarCost(energy.singular_sin_threshold());
    problem_->AddResidualBlock(cost, weighted[static_cast<int>(term.weight)],
                               block(c[0]), block(c[1]), block(c[2]),
                               block(c[3]));
  }
  for (const CornerTerm& term : energy.corner_terms()) {
    if (fixed[term.apex] && fixed[term.a] && fixed[term.b]) {
      constant_ += term.weight * CornerAngleTerm(x.col(term.apex),
                                                 x.col(term.a), x.col(term.b));
      continue;
    }
    ceres::CostFunction* cost =
        form == ResidualForm::kChord
            ? static_cast<ceres::CostFunction*>(new CornerChordCost())
            : new CornerScalarCost(energy.singular_sin_threshold());
    problem_->AddResidualBlock(cost, weighted[static_cast<int>(term.weight)],
                               block(term.apex), block(term.a), block(term.b));
  }
  for (int v = 0; v < positions->cols(); ++v) {
    if (!problem_->HasParameterBlock(block(v))) continue;
    if (fixed[v]) {
      problem_->SetParameterBlockConstant(block(v));
    } else {
      ++num_free_;
    }
  }
}

// Out of line: ChordLoss is complete only here.
WillmoreProblem::~WillmoreProblem() = default;

void WillmoreProblem::AddProximalTerms(const Eigen::Matrix3Xd* target,
                                       const double* dt) {
  for (int v = 0; v < positions_->cols(); ++v) {
    double* x = positions_->col(v).data();
    if (fixed_[v] || !problem_->HasParameterBlock(x)) continue;
    problem_->AddResidualBlock(new ProximalCost(target->col(v).data(), dt),
                               nullptr, x);
  }
}

}  // namespace willmore
