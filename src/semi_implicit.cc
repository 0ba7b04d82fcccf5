#include "willmore/semi_implicit.h"

#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <chrono>
#include <vector>

#include "willmore/linearized_operator.h"

namespace willmore {

std::string SemiImplicitLinearSolverName(SemiImplicitLinearSolver solver) {
  switch (solver) {
    case SemiImplicitLinearSolver::kSparseLu:
      return "lu";
    case SemiImplicitLinearSolver::kLdlt:
      return "ldlt";
    case SemiImplicitLinearSolver::kBiCgStab:
      return "bicgstab";
    case SemiImplicitLinearSolver::kConjugateGradient:
      return "cg";
  }
  return "?";
}

bool ParseSemiImplicitLinearSolver(const std::string& text,
                                   SemiImplicitLinearSolver* solver) {
  for (SemiImplicitLinearSolver s :
       {SemiImplicitLinearSolver::kSparseLu, SemiImplicitLinearSolver::kLdlt,
        SemiImplicitLinearSolver::kBiCgStab,
        SemiImplicitLinearSolver::kConjugateGradient}) {
    if (text == SemiImplicitLinearSolverName(s)) {
      *solver = s;
      return true;
    }
  }
  return false;
}

SemiImplicitStepper::SemiImplicitStepper(const WillmoreEnergy& energy,
                                         const std::vector<char>& fixed,
                                         SemiImplicitLinearSolver solver)
    : energy_(energy), free_index_(fixed.size(), -1), solver_(solver) {
  for (size_t v = 0; v < fixed.size(); ++v) {
    if (!fixed[v]) free_index_[v] = num_free_++;
  }
  // The pattern: every pair of free vertices that share a term, and the
  // diagonal.
  std::vector<Eigen::Triplet<double>> pattern;
  auto add_block = [&](const int* vertices, int size) {
    for (int s = 0; s < size; ++s) {
      for (int t = 0; t < size; ++t) {
        const int r = free_index_[vertices[s]], c = free_index_[vertices[t]];
        if (r >= 0 && c >= 0) pattern.emplace_back(r, c, 0.0);
      }
    }
  };
  for (const DiamondTerm& term : energy.diamond_terms())
    add_block(term.diamond.cycle.data(), 4);
  for (const CornerTerm& term : energy.corner_terms()) {
    const int v[3] = {term.apex, term.a, term.b};
    add_block(v, 3);
  }
  for (int i = 0; i < num_free_; ++i) pattern.emplace_back(i, i, 0.0);
  system_.resize(num_free_, num_free_);
  system_.setFromTriplets(pattern.begin(), pattern.end());
  system_.makeCompressed();
  auto slot = [&](int vertex_r, int vertex_c) {
    const int r = free_index_[vertex_r], c = free_index_[vertex_c];
    if (r < 0 || c < 0) return -1;
    const int* rows = system_.innerIndexPtr();
    const int* begin = rows + system_.outerIndexPtr()[c];
    const int* end = rows + system_.outerIndexPtr()[c + 1];
    return static_cast<int>(std::lower_bound(begin, end, r) - rows);
  };
  for (const DiamondTerm& term : energy.diamond_terms()) {
    for (int s = 0; s < 4; ++s) {
      for (int t = 0; t < 4; ++t) {
        diamond_slots_.push_back(
            slot(term.diamond.cycle[s], term.diamond.cycle[t]));
      }
    }
  }
  for (const CornerTerm& term : energy.corner_terms()) {
    const int v[3] = {term.apex, term.a, term.b};
    for (int s = 0; s < 3; ++s) {
      for (int t = 0; t < 3; ++t) corner_slots_.push_back(slot(v[s], v[t]));
    }
  }
  for (int v = 0; v < static_cast<int>(fixed.size()); ++v) {
    if (free_index_[v] >= 0) diagonal_slots_.push_back(slot(v, v));
  }
  if (solver_ == SemiImplicitLinearSolver::kSparseLu) {
    lu_ = std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<double>>>();
    lu_->analyzePattern(system_);
  } else if (solver_ == SemiImplicitLinearSolver::kLdlt) {
    ldlt_ =
        std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
    ldlt_->analyzePattern(system_);
  }
}

void SemiImplicitStepper::Assemble(const Eigen::Matrix3Xd& x, double dt) {
  double* values = system_.valuePtr();
  std::fill(values, values + system_.nonZeros(), 0.0);
  DiamondAngleDerivative d;
  const std::vector<DiamondTerm>& diamonds = energy_.diamond_terms();
  for (size_t k = 0; k < diamonds.size(); ++k) {
    const std::array<int, 4>& c = diamonds[k].diamond.cycle;
    const Eigen::Vector3d p[4] = {x.col(c[0]), x.col(c[1]), x.col(c[2]),
                                  x.col(c[3])};
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleAndDerivative(points, energy_.singular_sin_threshold(), &d);
    if (d.singular) continue;
    const Eigen::Matrix4d block =
        DiamondOperatorBlock(d.coefficients, diamonds[k].weight);
    const int* slots = &diamond_slots_[16 * k];
    for (int s = 0; s < 4; ++s) {
      for (int t = 0; t < 4; ++t) {
        if (slots[4 * s + t] >= 0) values[slots[4 * s + t]] += block(s, t);
      }
    }
  }
  CornerAngleDerivative a;
  const std::vector<CornerTerm>& corners = energy_.corner_terms();
  for (size_t k = 0; k < corners.size(); ++k) {
    const CornerTerm& term = corners[k];
    CornerAngleTermAndDerivative(x.col(term.apex), x.col(term.a), x.col(term.b),
                                 energy_.singular_sin_threshold(), &a);
    if (a.singular) continue;
    const Eigen::Matrix3d block = CornerOperatorBlock(a, term.weight);
    const int* slots = &corner_slots_[9 * k];
    for (int s = 0; s < 3; ++s) {
      for (int t = 0; t < 3; ++t) {
        if (slots[3 * s + t] >= 0) values[slots[3 * s + t]] += block(s, t);
      }
    }
  }
  for (int slot : diagonal_slots_) values[slot] += 1 / dt;
}

void SemiImplicitStepper::ExplicitStep(const Eigen::Matrix3Xd& x, double dt,
                                       Eigen::Matrix3Xd* out) {
  Eigen::Matrix3Xd gradient;
  energy_.Evaluate(x, &gradient);
  *out = x;
  for (int v = 0; v < x.cols(); ++v) {
    if (free_index_[v] >= 0) out->col(v) -= dt * gradient.col(v);
  }
}

bool SemiImplicitStepper::Step(const Eigen::Matrix3Xd& x, double dt,
                               Eigen::Matrix3Xd* out, double* linear_time) {
  Eigen::Matrix3Xd gradient;
  energy_.Evaluate(x, &gradient);
  Assemble(x, dt);
  const Eigen::SparseMatrix<double>& A = system_;
  Eigen::MatrixXd rhs(num_free_, 3);
  for (int v = 0; v < x.cols(); ++v) {
    if (free_index_[v] >= 0)
      rhs.row(free_index_[v]) = -gradient.col(v).transpose();
  }
  const auto start = std::chrono::steady_clock::now();
  Eigen::MatrixXd dx;
  bool ok = false;
  switch (solver_) {
    case SemiImplicitLinearSolver::kSparseLu: {
      lu_->factorize(A);
      ok = lu_->info() == Eigen::Success;
      if (ok) dx = lu_->solve(rhs);
      break;
    }
    case SemiImplicitLinearSolver::kConjugateGradient: {
      Eigen::ConjugateGradient<Eigen::SparseMatrix<double>,
                               Eigen::Lower | Eigen::Upper>
          cg;
      cg.setTolerance(1e-10);
      cg.setMaxIterations(500);
      cg.compute(A);
      dx = cg.solve(rhs);
      ok = cg.info() == Eigen::Success && dx.allFinite();
      if (ok) break;
      // Not positive definite at this dt, or too slow: factorise instead.
      if (!ldlt_) {
        ldlt_ = std::make_unique<
            Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
        ldlt_->analyzePattern(A);
      }
      [[fallthrough]];
    }
    case SemiImplicitLinearSolver::kLdlt: {
      ldlt_->factorize(A);
      ok = ldlt_->info() == Eigen::Success;
      if (ok) dx = ldlt_->solve(rhs);
      // LDL^T without pivoting can meet a zero pivot on an indefinite
      // system; LU with partial pivoting then takes over.
      if (!ok || !dx.allFinite()) {
        if (!lu_) {
          lu_ =
              std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<double>>>();
          lu_->analyzePattern(A);
        }
        lu_->factorize(A);
        ok = lu_->info() == Eigen::Success;
        if (ok) dx = lu_->solve(rhs);
      }
      break;
    }
    case SemiImplicitLinearSolver::kBiCgStab: {
      Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>>
          bicg;
      bicg.setTolerance(1e-12);
      bicg.compute(A);
      ok = bicg.info() == Eigen::Success;
      if (ok) {
        dx = bicg.solve(rhs);
        ok = bicg.info() == Eigen::Success;
      }
      break;
    }
  }
  *linear_time +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  if (!ok || !dx.allFinite()) return false;
  *out = x;
  for (int v = 0; v < x.cols(); ++v) {
    if (free_index_[v] >= 0) out->col(v) += dx.row(free_index_[v]).transpose();
  }
  return true;
}

}  // namespace willmore
