#include "willmore/solver_options.h"

#include <utility>

namespace willmore {
namespace {

const std::pair<SolverKind, const char*> kSolverNames[] = {
    {SolverKind::kLevenbergMarquardt, "lm"},
    {SolverKind::kDogleg, "dogleg"},
    {SolverKind::kLbfgs, "lbfgs"},
    {SolverKind::kBfgs, "bfgs"},
    {SolverKind::kNonlinearConjugateGradient, "ncg"},
    {SolverKind::kSteepestDescent, "steepest"},
    {SolverKind::kGradientLbfgs, "gradient-lbfgs"},
    {SolverKind::kGradientNcg, "gradient-ncg"},
    {SolverKind::kPreconditionedLbfgs, "preconditioned-lbfgs"},
    {SolverKind::kPreconditionedNcg, "preconditioned-ncg"},
    {SolverKind::kSemiImplicit, "semi-implicit"},
    {SolverKind::kNewton, "newton"},
};

}  // namespace

// The squared mean length of the edges of the energy's diamonds.
int LbfgsRank(const SolverOptions& options, int num_variables) {
  if (options.lbfgs_rank > 0) return options.lbfgs_rank;
  const bool large = options.solver == SolverKind::kPreconditionedLbfgs &&
                     num_variables >= kSmallerLbfgsFromUnknowns;
  return large ? 10 : 20;
}

double MeanInteriorEdgeLengthSquared(const WillmoreEnergy& energy,
                                     const Eigen::Matrix3Xd& x) {
  double sum = 0;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    sum += (x.col(term.diamond.i()) - x.col(term.diamond.j())).norm();
  }
  const double mean =
      energy.diamond_terms().empty()
          ? 1.0
          : sum / static_cast<double>(energy.diamond_terms().size());
  return mean * mean;
}

std::string SolverName(SolverKind kind) {
  for (const auto& [k, name] : kSolverNames) {
    if (k == kind) return name;
  }
  return "?";
}

bool ParseSolver(const std::string& text, SolverKind* kind) {
  for (const auto& [k, name] : kSolverNames) {
    if (text == name) {
      *kind = k;
      return true;
    }
  }
  return false;
}

std::vector<std::string> SolverNames() {
  std::vector<std::string> names;
  for (const auto& entry : kSolverNames) names.push_back(entry.second);
  return names;
}

bool IsCeresProblemSolver(SolverKind kind) {
  return kind != SolverKind::kGradientLbfgs &&
         kind != SolverKind::kGradientNcg &&
         kind != SolverKind::kPreconditionedLbfgs &&
         kind != SolverKind::kPreconditionedNcg &&
         kind != SolverKind::kSemiImplicit && kind != SolverKind::kNewton;
}

bool IsTrustRegionSolver(SolverKind kind) {
  return kind == SolverKind::kLevenbergMarquardt || kind == SolverKind::kDogleg;
}

}  // namespace willmore
