#include "willmore/semi_implicit.h"

#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "supernodal_cholesky.h"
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
    if (num_free_ >= kSupernodalFromUnknowns) {
      supernodal_ = std::make_unique<SupernodalCholesky>();
      supernodal_->Analyze(system_);
    } else {
      ldlt_ = std::make_unique<
          Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
      ldlt_->analyzePattern(system_);
    }
  }
}

SemiImplicitStepper::~SemiImplicitStepper() = default;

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
  if (gradient_filter_) gradient_filter_(x, &gradient);
  *out = x;
  for (int v = 0; v < x.cols(); ++v) {
    if (free_index_[v] >= 0) out->col(v) -= dt * gradient.col(v);
  }
}

namespace {

using RowMatrixX3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Runs work(begin, end, part) over rows [0, n) in two halves, on two
// threads for large n: once the system leaves the caches one core cannot
// draw all the memory bandwidth (on one thread the CG step's time per
// vertex grew 1.55 times from 10k to 655k vertices).
template <typename Work>
void OverRows(int n, const Work& work) {
  if (n < 100000 || std::thread::hardware_concurrency() < 2) {
    work(0, n, 0);
    return;
  }
  const int middle = n / 2;
  std::thread other([&] { work(middle, n, 1); });
  work(0, middle, 0);
  other.join();
}

}  // namespace

bool ThreeColumnConjugateGradient(const Eigen::SparseMatrix<double>& A,
                                  const Eigen::MatrixXd& b, double tolerance,
                                  int max_iterations, Eigen::MatrixXd* x) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* values = A.valuePtr();
  Eigen::VectorXd inverse_diagonal(n);
  for (int c = 0; c < n; ++c) {
    double d = 0;
    for (int k = outer[c]; k < outer[c + 1]; ++k) {
      if (inner[k] == c) d = values[k];
    }
    if (!(d > 0)) return false;
    inverse_diagonal[c] = 1 / d;
  }
  RowMatrixX3 X = RowMatrixX3::Zero(n, 3), R = b, Z(n, 3), P(n, 3), Q(n, 3);
  const Eigen::Array3d b_norm = b.colwise().norm().transpose().array();
  Z = inverse_diagonal.asDiagonal() * R;
  P = Z;
  Eigen::Array3d rz = (R.array() * Z.array()).colwise().sum().transpose();
  Eigen::Array3d r_norm = R.colwise().norm().transpose().array();
  // Per-half partial sums of the reductions.
  Eigen::Array3d part_pq[2], part_rz[2], part_rr[2];
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    if ((r_norm <= tolerance * b_norm).all()) {
      *x = X;
      return true;
    }
    // Q = A P (column c of the symmetric A is row c: one pass over A for
    // all three coordinates) and P . Q.
    OverRows(n, [&](int begin, int end, int part) {
      Eigen::Array3d pq = Eigen::Array3d::Zero();
      for (int c = begin; c < end; ++c) {
        double q0 = 0, q1 = 0, q2 = 0;
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
          const double a = values[k];
          const double* p = P.data() + 3 * inner[k];
          q0 += a * p[0];
          q1 += a * p[1];
          q2 += a * p[2];
        }
        Q(c, 0) = q0;
        Q(c, 1) = q1;
        Q(c, 2) = q2;
        pq += P.row(c).transpose().array() * Eigen::Array3d(q0, q1, q2);
      }
      part_pq[part] = pq;
    });
    const Eigen::Array3d pq =
        part_pq[0] + (n < 100000 || std::thread::hardware_concurrency() < 2
                          ? Eigen::Array3d::Zero()
                          : part_pq[1]);
    Eigen::Array3d alpha = Eigen::Array3d::Zero();
    for (int c = 0; c < 3; ++c) {
      if (r_norm[c] <= tolerance * b_norm[c]) continue;  // converged column
      if (!(pq[c] > 0)) return false;
      alpha[c] = rz[c] / pq[c];
    }
    OverRows(n, [&](int begin, int end, int part) {
      Eigen::Array3d rz_part = Eigen::Array3d::Zero();
      Eigen::Array3d rr_part = Eigen::Array3d::Zero();
      for (int c = begin; c < end; ++c) {
        X.row(c) += (alpha * P.row(c).transpose().array()).matrix().transpose();
        R.row(c) -= (alpha * Q.row(c).transpose().array()).matrix().transpose();
        Z.row(c) = inverse_diagonal[c] * R.row(c);
        rz_part += R.row(c).transpose().array() * Z.row(c).transpose().array();
        rr_part += R.row(c).transpose().array().square();
      }
      part_rz[part] = rz_part;
      part_rr[part] = rr_part;
    });
    const bool two = !(n < 100000 || std::thread::hardware_concurrency() < 2);
    const Eigen::Array3d rz_next =
        part_rz[0] + (two ? part_rz[1] : Eigen::Array3d::Zero());
    r_norm = (part_rr[0] + (two ? part_rr[1] : Eigen::Array3d::Zero())).sqrt();
    Eigen::Array3d beta = Eigen::Array3d::Zero();
    for (int c = 0; c < 3; ++c) {
      if (rz[c] != 0) beta[c] = rz_next[c] / rz[c];
    }
    OverRows(n, [&](int begin, int end, int) {
      for (int c = begin; c < end; ++c) {
        P.row(c) = Z.row(c) +
                   (beta * P.row(c).transpose().array()).matrix().transpose();
      }
    });
    rz = rz_next;
  }
  return false;
}

bool SemiImplicitStepper::Step(const Eigen::Matrix3Xd& x, double dt,
                               Eigen::Matrix3Xd* out, double* linear_time) {
  Eigen::Matrix3Xd gradient;
  energy_.Evaluate(x, &gradient);
  if (gradient_filter_) gradient_filter_(x, &gradient);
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
      ok = ThreeColumnConjugateGradient(A, rhs, 1e-10, 500, &dx);
      if (ok) break;
      // Not positive definite at this dt, or too slow: factorise instead.
      [[fallthrough]];
    }
    case SemiImplicitLinearSolver::kLdlt: {
      // A large system that is positive definite (1/dt dominating K's
      // negative part) is CHOLMOD's supernodal LL^T: 41k vertices, a step
      // in 0.51 s against 4.30 s (build/tools/scaling_benchmark).
      // Otherwise, and below kSupernodalFromUnknowns, Eigen's LDL^T.
      // A refusal costs up to a factorisation: after one, the next
      // kSolvesAfterRefusal solves go to LDL^T directly.  (The noisy 41k
      // sphere's default flow is indefinite down to dt = 4.9e-6.)
      if (supernodal_skips_ > 0) {
        --supernodal_skips_;
      } else if (num_free_ >= kSupernodalFromUnknowns) {
        if (!supernodal_) {
          supernodal_ = std::make_unique<SupernodalCholesky>();
          supernodal_->Analyze(A);
        }
        ok = supernodal_->Factorize(A);
        if (ok) {
          dx = supernodal_->Solve(rhs);
          ok = dx.allFinite();
        }
        if (ok) break;
        supernodal_skips_ = kSolvesAfterRefusal;
      }
      if (!ldlt_) {
        ldlt_ = std::make_unique<
            Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
        ldlt_->analyzePattern(A);
      }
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
