#include "trust_region_newton.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "bilaplace_preconditioner.h"
#include "ceres_driver.h"
#include "willmore/willmore_hessian.h"

namespace willmore {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since)
      .count();
}

// The bi-Laplace metric M = A^2 and its inverse, on vectors ordered vertex
// by vertex, x y z.
class BiLaplaceMetric {
 public:
  explicit BiLaplaceMetric(const BiLaplacePreconditioner* a) : a_(a) {}
  // y = M x.
  void Apply(const Eigen::VectorXd& x, Eigen::VectorXd* y) const {
    half_.resize(x.size());
    y->resize(x.size());
    a_->MultiplyVertexMajor(x.data(), half_.data());
    a_->MultiplyVertexMajor(half_.data(), y->data());
  }
  // y = M^{-1} r, or under constraints with gradients J (the rows of
  // SetConstraints), its projection onto the tangent space J y = 0 in M's
  // metric: y = M^{-1} r - Y (J Y)^{-1} Y^T r with Y = M^{-1} J^T (the
  // projected preconditioner of Gould, Hribar and Nocedal 2001, which keeps
  // CG's iterates on the tangent space).
  void ApplyInverse(const Eigen::VectorXd& r, Eigen::VectorXd* y) const {
    *y = r;
    SolveM(y->data());
    if (y_.cols() > 0) *y -= y_ * gram_.solve(y_.transpose() * r);
  }
  // The constraint gradients as the columns of `jacobian` (none: no
  // constraint).
  void SetConstraints(const Eigen::MatrixXd& jacobian) {
    y_.resize(jacobian.rows(), jacobian.cols());
    for (int k = 0; k < jacobian.cols(); ++k) {
      Eigen::VectorXd column = jacobian.col(k);
      SolveM(column.data());
      y_.col(k) = column;
    }
    gram_.compute(jacobian.transpose() * y_);
  }

 private:
  // x <- M^{-1} x = A^{-1} A^{-1} x, in place.
  void SolveM(double* x) const {
    a_->SolveVertexMajor(x);
    a_->SolveVertexMajor(x);
  }

  const BiLaplacePreconditioner* a_;
  mutable Eigen::VectorXd half_;
  Eigen::MatrixXd y_;
  Eigen::LDLT<Eigen::MatrixXd> gram_;
};

struct SubproblemResult {
  Eigen::VectorXd step;
  double step_metric_norm = 0;  // |step|_M
  double predicted_decrease = 0;
  int iterations = 0;
  bool on_boundary = false;
  bool negative_curvature = false;
};

// The positive tau with |z + tau d|_M = radius, from z^T M z, z^T M d and
// d^T M d.
double ToBoundary(double zz, double zd, double dd, double radius) {
  const double discriminant =
      std::max(0.0, zd * zd + dd * (radius * radius - zz));
  return (-zd + std::sqrt(discriminant)) / dd;
}

// Steihaug's truncated preconditioned CG for min g^T p + p^T H_l p / 2,
// |p|_M <= radius, with H_l = H + regularisation M (Nocedal and Wright,
// Algorithm 7.2, with the M-norms of the iterates updated by recurrence);
// the predicted decrease is that of the unregularised model.
SubproblemResult SolveSubproblem(const WillmoreHessian& hessian,
                                 const BiLaplaceMetric& metric,
                                 const Eigen::VectorXd& g, double radius,
                                 double forcing, double regularisation,
                                 int max_iterations, bool projected) {
  SubproblemResult out;
  const int size = static_cast<int>(g.size());
  Eigen::VectorXd z = Eigen::VectorXd::Zero(size), r = g, y, d, hd;
  metric.ApplyInverse(r, &y);
  d = -y;
  double ry = r.dot(y), zz = 0, zd = 0, dd = ry;
  // Under constraints r keeps its normal part; its size in the tangent
  // space is sqrt(r^T y).
  auto residual_size = [&] {
    return projected ? std::sqrt(std::max(0.0, ry)) : r.norm();
  };
  const double tolerance = forcing * residual_size();
  Eigen::VectorXd md;
  for (int j = 0; j < max_iterations && residual_size() > tolerance; ++j) {
    ++out.iterations;
    hessian.Multiply(d, &hd);
    metric.Apply(d, &md);
    hd += regularisation * md;
    const double curvature = d.dot(hd);
    if (!(curvature > 0)) {
      z += ToBoundary(zz, zd, dd, radius) * d;
      out.on_boundary = out.negative_curvature = true;
      break;
    }
    const double alpha = ry / curvature;
    const double zz_next = zz + 2 * alpha * zd + alpha * alpha * dd;
    if (zz_next >= radius * radius) {
      z += ToBoundary(zz, zd, dd, radius) * d;
      out.on_boundary = true;
      break;
    }
    z += alpha * d;
    r += alpha * hd;
    zz = zz_next;
    metric.ApplyInverse(r, &y);
    const double ry_next = r.dot(y);
    const double beta = ry_next / ry;
    ry = ry_next;
    zd = beta * (zd + alpha * dd);
    dd = ry + beta * beta * dd;
    d = beta * d - y;
  }
  out.step_metric_norm = out.on_boundary ? radius : std::sqrt(zz);
  hessian.Multiply(z, &hd);  // H alone
  out.predicted_decrease = -(g.dot(z) + 0.5 * z.dot(hd));
  out.step = std::move(z);
  return out;
}

// The range of the regularisation's factor: it starts at the smallest,
// triples after a subproblem that met negative curvature and halves back
// after a step that the model predicted well.  Measured (solver_benchmark
// --target=0, to |grad W| < 1e-12 of the start; iterations on ico4 and on
// the noisy 642-vertex sphere): with lambda scaled by |g| / |g_0| and H's
// Rayleigh quotient at the start instead, fixed factors of 0.1 and 0.3 took
// 9 and 31 (15 on negative curvature), 14 and 11; as here, smallest factors
// of 1, 0.3, 0.1 and 0.03 took 11 and 22, 10 and 9, 17 and 23, 22 and 24.
// With no regularisation (Steihaug's method alone) ico4 stalled at
// W = 5e-13 with |grad W| at 1e-10 of its start after 40 iterations, half
// of them rejected: steps along the sphere's null space, where the model is
// flat and W is not.
constexpr double kSmallestRegularisation = 0.3;
constexpr double kLargestRegularisation = 10;

}  // namespace

NewtonStatistics MinimizeByNewton(
    const WillmoreEnergy& energy, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules,
    ProgressTracker* tracker, Eigen::Matrix3Xd* positions,
    SolveSummary* summary, const ConstraintProjector* constraints) {
  NewtonStatistics statistics;
  std::vector<int> free_vertices, variable_of_vertex(positions->cols(), -1);
  for (int v = 0; v < positions->cols(); ++v) {
    if (fixed[v]) continue;
    variable_of_vertex[v] = static_cast<int>(free_vertices.size());
    free_vertices.push_back(v);
  }
  const int n = static_cast<int>(free_vertices.size());
  const int threads = Threads(options.num_threads);
  const double h = std::sqrt(MeanInteriorEdgeLengthSquared(energy, *positions));
  const std::unique_ptr<BiLaplacePreconditioner> preconditioner =
      MinimisationPreconditioner(energy, *positions, free_vertices,
                                 options.preconditioner_shift);
  BiLaplaceMetric metric(preconditioner.get());
  WillmoreHessian hessian(energy, variable_of_vertex);
  auto gather = [&](const Eigen::Matrix3Xd& full, Eigen::VectorXd* out) {
    out->resize(3 * n);
    for (int i = 0; i < n; ++i)
      out->segment<3>(3 * i) = full.col(free_vertices[i]);
  };

  // W at a point, grad W over the free vertices, and the size of grad W
  // that the tests read: its tangential part under constraints (which
  // vanishes at a constrained critical point), with the multipliers.
  struct State {
    double W = 0;
    Eigen::VectorXd g;
    double gradient_norm = 0;
    ConstraintMultipliers multipliers;
  };
  Eigen::Matrix3Xd gradient;
  auto evaluate = [&](const Eigen::Matrix3Xd& x, State* state) {
    state->W = energy.Evaluate(x, &gradient);
    gather(gradient, &state->g);
    if (constraints) {
      state->multipliers = constraints->ProjectGradient(x, &gradient);
      Eigen::VectorXd tangential;
      gather(gradient, &tangential);
      state->gradient_norm = tangential.norm();
    } else {
      state->gradient_norm = state->g.norm();
    }
    ++summary->residual_evaluations;
  };
  State current, trial_state;
  evaluate(*positions, &current);
  double known[2] = {current.W, current.gradient_norm};
  if (!tracker->Record(0, *positions, 0, true, known)) return statistics;
  const double initial_gradient = current.gradient_norm;
  // W is a sum of |V| terms W_v = (sum of beta) - 2 pi, each known to a few
  // ulps of 2 pi: below this, decreases are roundoff.
  const double W_floor = 1e-15 * energy.num_counted_slots();
  tracker->set_roundoff(W_floor);
  // The first radius: a step whose bi-Laplace norm is one mean edge length
  // a vertex; the ratio test adjusts it from there.
  const double initial_radius = std::sqrt(static_cast<double>(n));
  double radius = initial_radius;
  Eigen::Matrix3Xd trial = *positions;
  int iteration = 0;
  int rejected_in_a_row = 0;
  // The regularisation lambda = factor h |g|_rms (see the header).
  double factor = kSmallestRegularisation;
  while (iteration < rules.max_iterations) {
    if (current.gradient_norm <=
        options.gradient_tolerance * initial_gradient) {
      summary->termination = Termination::kConvergence;
      summary->message = "|grad W| fell below gradient_tolerance (" +
                         std::to_string(options.gradient_tolerance) +
                         ") of its start";
      break;
    }
    ++iteration;
    auto start = std::chrono::steady_clock::now();
    hessian.Evaluate(*positions, threads);
    if (constraints) {
      // The Lagrangian W + sigma A - p V, and the tangent space.
      hessian.AddMeasureHessians(*positions, constraints->triangles(),
                                 current.multipliers.tension,
                                 -current.multipliers.pressure);
      Eigen::VectorXd violations;
      std::vector<Eigen::Matrix3Xd> gradients;
      constraints->Linearize(*positions, &violations, &gradients);
      Eigen::MatrixXd jacobian(3 * n, gradients.size());
      for (size_t k = 0; k < gradients.size(); ++k) {
        Eigen::VectorXd column;
        gather(gradients[k], &column);
        jacobian.col(k) = column;
      }
      metric.SetConstraints(jacobian);
    }
    statistics.hessian_time += Seconds(start);
    ++summary->jacobian_evaluations;
    start = std::chrono::steady_clock::now();
    const double relative_gradient = current.gradient_norm / initial_gradient;
    // Quadratic convergence asks for a residual falling like |g|, but not
    // below what the gradient tolerance needs.
    const double forcing = std::max(
        std::min(0.5, relative_gradient),
        std::min(0.5, 0.1 * options.gradient_tolerance / relative_gradient));
    const SubproblemResult sub = SolveSubproblem(
        hessian, metric, current.g, radius, forcing,
        factor * h * current.gradient_norm / std::sqrt(static_cast<double>(n)),
        std::max(50, 3 * n), constraints != nullptr);
    statistics.linear_solver_time += Seconds(start);
    statistics.conjugate_gradient_iterations += sub.iterations;
    statistics.negative_curvature_steps += sub.negative_curvature;
    for (int i = 0; i < n; ++i) {
      trial.col(free_vertices[i]) =
          positions->col(free_vertices[i]) + sub.step.segment<3>(3 * i);
    }
    // Under constraints the step is tangent to them, and the projection
    // back onto them is its second-order correction (the model's Hessian
    // is the Lagrangian's for that reason).
    const bool feasible =
        !constraints || constraints->Project(&trial, 1e-13, 20);
    bool accept = false;
    double ratio = 0;
    if (feasible) {
      evaluate(trial, &trial_state);
      const double actual = current.W - trial_state.W;
      if (sub.predicted_decrease > W_floor) {
        ratio = actual / sub.predicted_decrease;
        accept = std::isfinite(trial_state.W) && ratio > 1e-4;
      } else {
        // At W's roundoff: Newton's method on grad W = 0.
        accept = std::isfinite(trial_state.W) &&
                 trial_state.gradient_norm < current.gradient_norm &&
                 actual > -W_floor;
        ratio = accept ? 1 : 0;
      }
    }
    if (sub.negative_curvature) {
      factor = std::min(kLargestRegularisation, 3 * factor);
    } else if (ratio > 0.75) {
      factor = std::max(kSmallestRegularisation, factor / 2);
    }
    if (ratio < 0.25) {
      radius = 0.25 * sub.step_metric_norm;
    } else if (ratio > 0.75 && sub.on_boundary) {
      radius *= 2;
    }
    if (accept) {
      *positions = trial;
      std::swap(current, trial_state);
      rejected_in_a_row = 0;
    } else {
      ++rejected_in_a_row;
    }
    known[0] = current.W;
    known[1] = current.gradient_norm;
    if (!tracker->Record(iteration, *positions, radius, accept, known)) break;
    // Rejections at W's roundoff floor: nothing is left that roundoff does
    // not swamp.
    const bool at_floor = sub.predicted_decrease <= W_floor;
    if (!accept && at_floor &&
        (rejected_in_a_row >= 8 ||
         sub.step.norm() <= 1e-15 * positions->norm())) {
      summary->termination = Termination::kConvergence;
      summary->message = "no step lowers W or |grad W| beyond roundoff";
      break;
    }
    // A trust region that has shrunk a millionfold above the floor: W is not
    // smooth where the iterates are (a nearly cocircular diamond's kink,
    // where |grad W| stays large), unless grad W has all but vanished.
    if (radius < 1e-6 * initial_radius) {
      const double left = current.gradient_norm / initial_gradient;
      summary->termination =
          left <= 1e-6 ? Termination::kConvergence : Termination::kStalled;
      summary->message =
          "the trust region shrank to 1e-6 of its first radius with |grad W| "
          "at " +
          std::to_string(left) + " of its start" +
          (left <= 1e-6 ? std::string()
                        : std::string(": W has a kink here (a diamond near "
                                      "beta = 0), which the chord residual's "
                                      "lm and dogleg can pass"));
      break;
    }
  }
  statistics.iterations = iteration;
  if (summary->termination == Termination::kNone) {
    summary->termination = Termination::kNoConvergence;
    summary->message =
        "completed " + std::to_string(rules.max_iterations) + " iterations";
  }
  summary->message += "; " +
                      std::to_string(statistics.conjugate_gradient_iterations) +
                      " conjugate-gradient iterations, " +
                      std::to_string(statistics.negative_curvature_steps) +
                      " Newton steps on negative curvature";
  summary->linear_solver_time += statistics.linear_solver_time;
  return statistics;
}

}  // namespace willmore
