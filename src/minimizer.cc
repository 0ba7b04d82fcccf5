#include "willmore/minimizer.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>
#include <ceres/ordered_groups.h>
#include <glog/logging.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "bilaplace_preconditioner.h"
#include "ceres_driver.h"
#include "gradient_equations.h"
#include "trust_region_newton.h"
#include "willmore/diamond_angle.h"
#include "willmore/errors.h"
#include "willmore/flow.h"
#include "willmore/mesh_measures.h"

namespace willmore {
namespace {

// How a gradient-problem function holds area and volume constraints (none
// when `constraints` is null, and then every call below is a no-op).
//
// The constrained solvers minimise W(P(x)), P the projection onto the
// constraint set, with the gradient's tangential part, which is
// W(P(x))'s gradient only on the set; off it the two disagree.  Left alone,
// the parameters x drift from P(x) along the normals (by 0.3 edge lengths a
// vertex on the oblate 642-vertex spheroid) until the line search finds no
// descent.  The penalty (weight / 2) |x - P(x)|^2, with gradient
// weight (x - P(x)) (a normal vector, which the projection's Jacobian maps
// to zero), holds x near the set without changing a minimiser, which lies
// on it.
class ConstraintHold {
 public:
  ConstraintHold(const ConstraintProjector* constraints, double drift_weight)
      : constraints_(constraints), drift_weight_(drift_weight) {}

  // Projects `positions` (the parameters' x) onto the constraints,
  // remembering x - P(x) over the free vertices and its root-mean-square
  // size a vertex (drift()); false if the projection failed.
  bool Project(const std::vector<int>& free_vertices,
               Eigen::Matrix3Xd* positions) const {
    drift_ = 0;
    if (!constraints_) return true;
    offset_.resize(3, free_vertices.size());
    for (size_t i = 0; i < free_vertices.size(); ++i)
      offset_.col(i) = positions->col(free_vertices[i]);
    // A trial point that 20 steps cannot bring back is refused
    // (FarPoint).
    if (!constraints_->Project(positions, 1e-13, 20)) return false;
    for (size_t i = 0; i < free_vertices.size(); ++i)
      offset_.col(i) -= positions->col(free_vertices[i]);
    drift_ = free_vertices.empty()
                 ? 0
                 : offset_.norm() /
                       std::sqrt(static_cast<double>(free_vertices.size()));
    return true;
  }
  double drift() const { return drift_; }

  // grad W's tangential part at P(x).
  void ProjectGradient(const Eigen::Matrix3Xd& positions,
                       Eigen::Matrix3Xd* gradient) const {
    if (constraints_) constraints_->ProjectGradient(positions, gradient);
  }

  // Adds the drift penalty of the last Project to *cost and to the free
  // columns of *gradient (if not null).
  void AddDriftPenalty(const std::vector<int>& free_vertices, double* cost,
                       Eigen::Matrix3Xd* gradient) const {
    if (!constraints_ || drift_weight_ <= 0 || offset_.cols() == 0) return;
    *cost += 0.5 * drift_weight_ * offset_.squaredNorm();
    if (!gradient) return;
    for (size_t i = 0; i < free_vertices.size(); ++i)
      gradient->col(free_vertices[i]) += drift_weight_ * offset_.col(i);
  }

  // The evaluation of a trial point that the projection cannot bring back.
  // Without constraints the evaluation fails and Ceres shortens the step.
  // With them, such points are common (the preconditioned steps are long),
  // and Ceres 2.1's Wolfe line search gives up at the first failed
  // evaluation of its zoom phase (a 1106-vertex UV spheroid ended FAILURE
  // at iteration 0): the point gets a finite cost far above the last valid
  // one, which the line search backs away from, and that one's gradient.
  bool FarPoint(int num_parameters, double* cost, double* gradient) const {
    if (!constraints_) return false;
    *cost = 1e6 * (1 + std::abs(last_cost_));
    if (gradient) {
      const bool known =
          static_cast<int>(last_gradient_.size()) == num_parameters;
      for (int i = 0; i < num_parameters; ++i)
        gradient[i] = known ? last_gradient_[i] : 0;
    }
    return true;
  }

  // Remembers a valid evaluation for FarPoint.
  void Remember(double cost, const double* gradient, int num_parameters) const {
    if (!constraints_ || !std::isfinite(cost)) return;
    last_cost_ = cost;
    if (gradient) last_gradient_.assign(gradient, gradient + num_parameters);
  }

 private:
  const ConstraintProjector* constraints_;
  double drift_weight_;
  mutable double drift_ = 0;
  mutable Eigen::Matrix3Xd offset_;  // x - P(x), a column per free vertex
  mutable double last_cost_ = 0;
  mutable std::vector<double> last_gradient_;
};

// Ends a round of a constrained gradient-problem solve once its parameters
// x have drifted from their projection P(x) by more than `limit` (root mean
// square a vertex), despite the drift penalty (ConstraintHold); the next
// round starts from P(x).
class DriftCallback : public ceres::IterationCallback {
 public:
  DriftCallback(std::function<double()> drift, double limit)
      : drift_(std::move(drift)), limit_(limit) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary&) override {
    if (drift_() <= limit_) return ceres::SOLVER_CONTINUE;
    drifted_ = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  bool drifted() const { return drifted_; }
  void Reset() { drifted_ = false; }

 private:
  std::function<double()> drift_;
  double limit_;
  bool drifted_ = false;
};

// W and its gradient over the free vertices' coordinates.
class FreeVertexEnergy : public ceres::FirstOrderFunction {
 public:
  FreeVertexEnergy(const WillmoreEnergy& energy, std::vector<int> free_vertices,
                   const Eigen::Matrix3Xd& positions, ConstraintHold hold)
      : energy_(energy),
        free_(std::move(free_vertices)),
        hold_(std::move(hold)),
        scratch_(positions) {}

  bool Evaluate(const double* parameters, double* cost,
                double* gradient) const override {
    if (!Scatter(parameters, &scratch_))
      return hold_.FarPoint(NumParameters(), cost, gradient);
    *cost = energy_.Evaluate(scratch_, gradient ? &gradient_ : nullptr);
    if (gradient) hold_.ProjectGradient(scratch_, &gradient_);
    hold_.AddDriftPenalty(free_, cost, gradient ? &gradient_ : nullptr);
    if (gradient) {
      for (size_t i = 0; i < free_.size(); ++i) {
        for (int c = 0; c < 3; ++c)
          gradient[3 * i + c] = gradient_(c, free_[i]);
      }
    }
    hold_.Remember(*cost, gradient, NumParameters());
    return std::isfinite(*cost);
  }
  int NumParameters() const override {
    return 3 * static_cast<int>(free_.size());
  }

  // Under constraints, the positions are those of the parameters projected
  // onto the constraint set: the function minimised is W(P(x)); false if
  // the projection failed.
  bool Scatter(const double* parameters, Eigen::Matrix3Xd* positions) const {
    for (size_t i = 0; i < free_.size(); ++i) {
      for (int c = 0; c < 3; ++c)
        (*positions)(c, free_[i]) = parameters[3 * i + c];
    }
    return hold_.Project(free_, positions);
  }
  double drift() const { return hold_.drift(); }

 private:
  const WillmoreEnergy& energy_;
  std::vector<int> free_;
  ConstraintHold hold_;
  mutable Eigen::Matrix3Xd scratch_;
  mutable Eigen::Matrix3Xd gradient_;  // kept to avoid reallocation
};

// W over the preconditioned variables y (bilaplace_preconditioner.h): the
// parameters are the three columns of y, one coordinate after another.
class PreconditionedEnergy : public ceres::FirstOrderFunction {
 public:
  PreconditionedEnergy(const WillmoreEnergy& energy,
                       std::vector<int> free_vertices,
                       const Eigen::Matrix3Xd& positions,
                       const BiLaplacePreconditioner* preconditioner,
                       ConstraintHold hold)
      : energy_(energy),
        free_(std::move(free_vertices)),
        preconditioner_(preconditioner),
        hold_(std::move(hold)),
        scratch_(positions) {}

  bool Evaluate(const double* parameters, double* cost,
                double* gradient) const override {
    if (!Scatter(parameters, &scratch_))
      return hold_.FarPoint(NumParameters(), cost, gradient);
    *cost = energy_.Evaluate(scratch_, gradient ? &gradient_ : nullptr);
    const double W = *cost;
    if (gradient) hold_.ProjectGradient(scratch_, &gradient_);
    // |grad W| (its tangential part under constraints), before the drift
    // penalty.
    double gradient_norm = 0;
    if (gradient) {
      for (int v : free_) gradient_norm += gradient_.col(v).squaredNorm();
      gradient_norm = std::sqrt(gradient_norm);
    }
    hold_.AddDriftPenalty(free_, cost, gradient ? &gradient_ : nullptr);
    if (gradient) {
      const int n = static_cast<int>(free_.size());
      Eigen::MatrixXd g(n, 3);
      for (int i = 0; i < n; ++i)
        g.row(i) = gradient_.col(free_[i]).transpose();
      Eigen::Map<Eigen::MatrixXd>(gradient, n, 3) =
          preconditioner_->GradientToPreconditioned(g);
      // Remembered for the iteration callback, which sees this state next
      // when Ceres accepts it.
      known_W_ = W;
      known_gradient_norm_ = gradient_norm;
      known_parameters_.assign(parameters, parameters + NumParameters());
    }
    hold_.Remember(*cost, gradient, NumParameters());
    return std::isfinite(*cost);
  }

  // W and |grad W| (over the free vertices) if the last evaluation with a
  // gradient was at `parameters`.
  bool Known(const double* parameters, double* known) const {
    if (known_parameters_.size() != static_cast<size_t>(NumParameters()) ||
        !std::equal(known_parameters_.begin(), known_parameters_.end(),
                    parameters)) {
      return false;
    }
    known[0] = known_W_;
    known[1] = known_gradient_norm_;
    return true;
  }
  int NumParameters() const override {
    return 3 * static_cast<int>(free_.size());
  }

  void Gather(const Eigen::Matrix3Xd& positions, double* parameters) const {
    const int n = static_cast<int>(free_.size());
    Eigen::MatrixXd x(n, 3);
    for (int i = 0; i < n; ++i) x.row(i) = positions.col(free_[i]).transpose();
    if (preconditioner_->uses_multigrid()) {
      // x = origin + B y, from y = 0 (bilaplace_preconditioner.h).
      origin_ = x;
      std::fill(parameters, parameters + 3 * n, 0.0);
      // y = 0 again names another point: forget the last round's.
      scattered_parameters_.clear();
      known_parameters_.clear();
      return;
    }
    Eigen::Map<Eigen::MatrixXd>(parameters, n, 3) =
        preconditioner_->ToPreconditioned(x);
  }
  // x from y: a solve with the preconditioner, skipped when `parameters`
  // are those of the last scatter (the callback after an evaluation); under
  // constraints, projected onto them (false if that failed).
  bool Scatter(const double* parameters, Eigen::Matrix3Xd* positions) const {
    const int n = static_cast<int>(free_.size());
    if (scattered_parameters_.size() != static_cast<size_t>(3 * n) ||
        !std::equal(scattered_parameters_.begin(), scattered_parameters_.end(),
                    parameters)) {
      scattered_x_ = preconditioner_->FromPreconditioned(
          Eigen::Map<const Eigen::MatrixXd>(parameters, n, 3));
      if (origin_.size() > 0) scattered_x_ += origin_;
      scattered_parameters_.assign(parameters, parameters + 3 * n);
    }
    for (int i = 0; i < n; ++i)
      positions->col(free_[i]) = scattered_x_.row(i).transpose();
    return hold_.Project(free_, positions);
  }
  double drift() const { return hold_.drift(); }

 private:
  const WillmoreEnergy& energy_;
  std::vector<int> free_;
  const BiLaplacePreconditioner* preconditioner_;
  ConstraintHold hold_;
  mutable Eigen::Matrix3Xd scratch_;
  mutable Eigen::Matrix3Xd gradient_;
  mutable std::vector<double> scattered_parameters_, known_parameters_;
  mutable Eigen::MatrixXd scattered_x_;
  // The start, with a multigrid preconditioner (empty otherwise).
  mutable Eigen::MatrixXd origin_;
  mutable double known_W_ = 0, known_gradient_norm_ = 0;
};

}  // namespace

SolverKind AutomaticSolver(const WillmoreEnergy& energy,
                           const std::vector<char>& fixed,
                           const Eigen::Matrix3Xd& positions) {
  const bool smooth_closed = energy.boundary() == BoundaryMode::kNone &&
                             std::count(fixed.begin(), fixed.end(), 1) == 0 &&
                             energy.Statistics(positions).cocircular_edges == 0;
  return smooth_closed ? SolverKind::kPreconditionedLbfgs : SolverKind::kDogleg;
}

bool SolverTakesConstraints(SolverKind kind) {
  return kind == SolverKind::kSemiImplicit ||
         kind == SolverKind::kGradientLbfgs ||
         kind == SolverKind::kGradientNcg ||
         kind == SolverKind::kPreconditionedLbfgs ||
         kind == SolverKind::kPreconditionedNcg || kind == SolverKind::kNewton;
}

namespace {

// The constraint report of the result at `positions`.
void ReportConstraints(const WillmoreEnergy& energy,
                       const ConstraintProjector& constraints,
                       const Eigen::Matrix3Xd& positions,
                       SolveSummary* summary) {
  Eigen::Matrix3Xd gradient;
  energy.Evaluate(positions, &gradient);
  summary->constraints = constraints.Report(positions, gradient);
}

}  // namespace

bool ProgressTurnedLinear(const std::vector<IterationRecord>& trace) {
  double decreases[2] = {0, 0};
  int found = 0;
  double later_W = 0;
  bool have_later = false;
  for (auto r = trace.rbegin(); r != trace.rend() && found < 2; ++r) {
    if (!r->accepted) continue;
    if (have_later) decreases[found++] = r->W - later_W;
    later_W = r->W;
    have_later = true;
  }
  // decreases[0] is the last, decreases[1] the one before.
  return found == 2 && decreases[1] > 0 && decreases[0] > 0.25 * decreases[1];
}

namespace {

// Below this beta a diamond is near its cone point, where newton (like
// every gradient-driven solver) stalls and the chord residual does not.
constexpr double kHandOverMinBeta = 1e-3;
// Newton's rejected steps in a row that hand the solve back to the trust
// region (ico4's Newton stage rejects at most two in a row).
constexpr int kRejectionsToHandBack = 4;

// Minimize with lm or dogleg on the chord residual, handing over to newton
// (SolverOptions::newton_hand_over).  Measured on ico4 (2562 vertices,
// docs/solvers.md): lm alone reaches W 15.4 in 8 iterations (3 s), newton
// from where lm's progress turned linear reaches 1e-12 in about as many.
SolveSummary MinimizeHandingOverToNewton(const WillmoreEnergy& energy,
                                         const std::vector<char>& fixed,
                                         const SolverOptions& options,
                                         const StoppingRules& rules,
                                         Eigen::Matrix3Xd* positions) {
  SolverOptions trust_region = options;
  trust_region.newton_hand_over = false;
  const std::string trust_region_name = SolverName(options.solver) + " (chord)";
  StoppingRules first = rules;
  first.hand_over = [&energy](const std::vector<IterationRecord>& trace,
                              const Eigen::Matrix3Xd& x) {
    return ProgressTurnedLinear(trace) &&
           energy.Statistics(x).min_beta > kHandOverMinBeta;
  };
  SolveSummary total = Minimize(energy, fixed, trust_region, first, positions);
  total.stages.push_back({trust_region_name, 0});
  if (total.termination != Termination::kHandOver) return total;
  const int handed_over_at = total.trace.back().iteration;
  // Each later stage starts from the last one's result, its first record
  // being that state again, and has the iterations left.
  auto next_rules = [&] {
    StoppingRules next = NextStageRules(rules, total);
    next.max_iterations =
        std::max(1, rules.max_iterations - total.trace.back().iteration);
    return next;
  };
  SolverOptions newton = options;
  newton.solver = SolverKind::kNewton;
  total.stages.push_back({"newton", handed_over_at + 1});
  // Newton near a kink rejects step after step while its trust region
  // shrinks (the spot's horn: 180 iterations before it called the stall):
  // kRejectionsToHandBack rejected steps in a row hand back at once.
  StoppingRules polish_rules = next_rules();
  polish_rules.hand_over = [](const std::vector<IterationRecord>& trace,
                              const Eigen::Matrix3Xd&) {
    if (trace.size() < static_cast<size_t>(kRejectionsToHandBack)) return false;
    return std::all_of(trace.end() - kRejectionsToHandBack, trace.end(),
                       [](const IterationRecord& r) { return !r.accepted; });
  };
  const SolveSummary polish =
      Minimize(energy, fixed, newton, polish_rules, positions);
  AppendStage(polish, &total);
  std::string message = trust_region_name + " for " +
                        std::to_string(handed_over_at) +
                        " iterations, then newton (the trust region's "
                        "progress had turned linear)";
  if (polish.termination == Termination::kStalled ||
      polish.termination == Termination::kFailure ||
      polish.termination == Termination::kHandOver) {
    // On a cone point: the trust region goes past it.
    total.stages.push_back(
        {trust_region_name, total.trace.back().iteration + 1});
    const SolveSummary rest =
        Minimize(energy, fixed, trust_region, next_rules(), positions);
    AppendStage(rest, &total);
    message += ", then " + trust_region_name + " again (newton " +
               (polish.termination == Termination::kHandOver
                    ? std::to_string(kRejectionsToHandBack) +
                          " rejected steps in a row"
                    : "stalled: " + polish.message) +
               ")";
  }
  total.message = message + "; " + total.message;
  total.final_W = energy.Evaluate(*positions);
  return total;
}

}  // namespace

SolveSummary Minimize(const WillmoreEnergy& energy,
                      const std::vector<char>& fixed,
                      const SolverOptions& options, const StoppingRules& rules,
                      Eigen::Matrix3Xd* positions,
                      const ConstraintProjector* constraints) {
  SolveSummary summary;
  if (constraints && constraints->targets().empty()) constraints = nullptr;
  // Only on closed meshes with nothing held: restorations and free
  // boundaries come to cone points, which newton cannot pass (the spot's
  // horn: newton crawled for 180 iterations before it stalled, and the
  // 200 iterations ended at W 560.47 against the trust region's 559.24).
  if (IsTrustRegionSolver(options.solver) && options.newton_hand_over &&
      options.residual == ResidualForm::kChord && !constraints &&
      energy.boundary() == BoundaryMode::kNone &&
      std::count(fixed.begin(), fixed.end(), 1) == 0) {
    return MinimizeHandingOverToNewton(energy, fixed, options, rules,
                                       positions);
  }
  if (constraints) {
    if (!SolverTakesConstraints(options.solver)) {
      throw OptionsError(
          "area and volume constraints are held by semi-implicit, "
          "gradient-lbfgs, gradient-ncg, preconditioned-lbfgs, "
          "preconditioned-ncg and newton, not by " +
          SolverName(options.solver) +
          " (a constraint couples every vertex: its normal equations would be "
          "dense)");
    }
    if (!constraints->Project(positions)) {
      throw SolverError(
          "the prescribed area and volume could not be reached from the "
          "input by projection (50 Gauss-Newton steps)");
    }
  }
  if (options.solver == SolverKind::kSemiImplicit) {
    FlowOptions flow;
    flow.integrator = Integrator::kSemiImplicit;
    flow.dt = options.relative_initial_dt *
              MeanInteriorEdgeLengthSquared(energy, *positions);
    flow.adaptive_dt = true;
    flow.solver = options;
    flow.steady_state_tolerance = options.function_tolerance;
    flow.constraints = constraints;
    summary = Flow(energy, fixed, flow, rules, positions);
    MarkStallsAtSingularDiamonds(energy, fixed, options, *positions, &summary);
    return summary;
  }
  ProgressTracker tracker(energy, fixed, rules, &summary);
  // Set where the result gets back the input's centroid and size.
  Eigen::Matrix3Xd start_positions;
  if (options.solver == SolverKind::kNewton) {
    if (std::count(fixed.begin(), fixed.end(), 1) == 0)
      start_positions = *positions;
    MinimizeByNewton(energy, fixed, options, rules, &tracker, positions,
                     &summary, constraints);
  } else if (IsCeresProblemSolver(options.solver)) {
    ceres::Solver::Options ceres_options =
        CeresSolverOptions(options, rules.max_iterations);
    ceres_options.max_lbfgs_rank = LbfgsRank(
        options,
        3 * static_cast<int>(std::count(fixed.begin(), fixed.end(), 0)));
    ceres_options.use_approximate_eigenvalue_bfgs_scaling =
        options.lbfgs_eigenvalue_scaling;
    SetFillReducingOrdering(energy, fixed, options.residual, positions,
                            &ceres_options);
    if (options.residual == ResidualForm::kGradient) {
      if (ceres_options.minimizer_type != ceres::TRUST_REGION) {
        throw OptionsError("the gradient residual takes lm or dogleg, not " +
                           SolverName(options.solver));
      }
      GradientEquationProblem problem(energy, fixed, positions);
      // Ceres' cost and gradient are those of |grad W|^2 / 2.
      SolveWithCeres(ceres_options, &problem.problem(), positions, &tracker,
                     &summary, /*gradient_is_W=*/false);
    } else {
      WillmoreProblem problem(energy, fixed, options.residual, positions);
      if (options.solver == SolverKind::kBfgs &&
          3 * problem.num_free_vertices() > 1000) {
        LOG(WARNING) << "dense BFGS on " << 3 * problem.num_free_vertices()
                     << " unknowns: expect it to be slow; lbfgs scales";
      }
      SolveWithCeres(ceres_options, &problem.problem(), positions, &tracker,
                     &summary);
    }
  } else {
    std::vector<int> free_vertices;
    for (int v = 0; v < positions->cols(); ++v) {
      if (!fixed[v]) free_vertices.push_back(v);
    }
    const bool preconditioned =
        options.solver == SolverKind::kPreconditionedLbfgs ||
        options.solver == SolverKind::kPreconditionedNcg;
    if (preconditioned &&
        free_vertices.size() == static_cast<size_t>(positions->cols())) {
      start_positions = *positions;
    }
    std::unique_ptr<BiLaplacePreconditioner> preconditioner;
    if (preconditioned) {
      preconditioner = MinimisationPreconditioner(
          energy, *positions, free_vertices, options.preconditioner_shift,
          kMultigridFromUnknowns);
    }
    std::vector<double> parameters(3 * free_vertices.size());
    ceres::FirstOrderFunction* function = nullptr;
    std::function<void()> scatter;
    std::function<void()> gather;
    std::function<bool(double*)> known;
    std::function<double()> drift;
    // The drift penalty's weight, 10 / h^2: of the order of W's stiffest
    // modes (K ~ 1 / h^2).  On the oblate 642-vertex start, 300 iterations
    // reach W 24.3 in 0.8 s with it (restarts alone, every iteration: 25.9
    // in 2.3 s); 0.1 / h^2 let the line search fail after 7 iterations, and
    // 100 / h^2 reached 24.7.
    const ConstraintHold hold(
        constraints,
        constraints ? 10 / MeanInteriorEdgeLengthSquared(energy, *positions)
                    : 0);
    if (preconditioned) {
      auto* f = new PreconditionedEnergy(energy, free_vertices, *positions,
                                         preconditioner.get(), hold);
      gather = [f, &parameters, positions] {
        f->Gather(*positions, parameters.data());
      };
      scatter = [f, &parameters, positions] {
        f->Scatter(parameters.data(), positions);
      };
      known = [f, &parameters](double* values) {
        return f->Known(parameters.data(), values);
      };
      drift = [f] { return f->drift(); };
      function = f;
    } else {
      auto* f = new FreeVertexEnergy(energy, free_vertices, *positions, hold);
      gather = [&free_vertices, &parameters, positions] {
        for (size_t i = 0; i < free_vertices.size(); ++i) {
          for (int c = 0; c < 3; ++c)
            parameters[3 * i + c] = (*positions)(c, free_vertices[i]);
        }
      };
      scatter = [f, &parameters, positions] {
        f->Scatter(parameters.data(), positions);
      };
      drift = [f] { return f->drift(); };
      function = f;
    }
    gather();
    ceres::GradientProblem problem(function);
    ceres::GradientProblemSolver::Options o;
    o.line_search_direction_type =
        options.solver == SolverKind::kGradientNcg ||
                options.solver == SolverKind::kPreconditionedNcg
            ? ceres::NONLINEAR_CONJUGATE_GRADIENT
            : ceres::LBFGS;
    o.max_num_iterations = rules.max_iterations;
    o.max_lbfgs_rank = LbfgsRank(options, function->NumParameters());
    o.use_approximate_eigenvalue_bfgs_scaling =
        options.lbfgs_eigenvalue_scaling;
    o.function_tolerance = options.function_tolerance;
    o.gradient_tolerance = options.gradient_tolerance;
    o.parameter_tolerance = 1e-14;
    o.logging_type = ceres::SILENT;
    o.update_state_every_iteration = true;
    // Under constraints Ceres' gradient is grad W's tangential part, which
    // the trace reports as |grad W| (it vanishes at a constrained critical
    // point).
    TrackingCallback callback(&tracker, positions, scatter,
                              /*cost_is_W=*/false,
                              /*gradient_is_W=*/!preconditioned, known);
    o.callbacks.push_back(&callback);
    // Under constraints, rounds that restart from the projected state when
    // the parameters drift by 0.1 edge lengths a vertex (DriftCallback), or
    // when a round that made progress ends early (the line search of a
    // function only nearly consistent with its gradient off the set).
    DriftCallback drift_callback(
        drift,
        0.1 * std::sqrt(MeanInteriorEdgeLengthSquared(energy, *positions)));
    if (constraints) o.callbacks.push_back(&drift_callback);
    ceres::GradientProblemSolver::Summary s;
    for (;;) {
      const double round_start_W = tracker.last_W();
      drift_callback.Reset();
      ceres::Solve(o, problem, parameters.data(), &s);
      scatter();
      summary.residual_evaluations += s.num_cost_evaluations;
      summary.jacobian_evaluations += s.num_gradient_evaluations;
      summary.evaluation_time += s.cost_evaluation_time_in_seconds +
                                 s.gradient_evaluation_time_in_seconds;
      const int done = callback.last_iteration();
      const bool progressed =
          tracker.last_W() < round_start_W - 1e-12 * std::abs(round_start_W);
      if (!constraints || done >= rules.max_iterations ||
          summary.termination != Termination::kNone ||
          !(drift_callback.drifted() || progressed))
        break;
      gather();
      callback.StartRound(done);
      o.max_num_iterations = rules.max_iterations - done;
    }
    if (drift_callback.drifted() && summary.termination == Termination::kNone) {
      summary.termination = Termination::kNoConvergence;
      summary.message =
          "completed " + std::to_string(rules.max_iterations) + " iterations";
    }
    SetTermination(s.termination_type, s.message, &summary);
  }
  tracker.Finish(positions);
  if (options.residual == ResidualForm::kGradient)
    MarkFalseConvergenceOfTheGradientEquations(&summary);
  // The preconditioned steps drift along W's similarity null space (the
  // noisy 10k sphere grew twelvefold): with nothing held, the result gets
  // back the input's centroid and size.
  // Under constraints the size is theirs, and only the centroid goes back.
  if (start_positions.cols() > 0) {
    if (constraints) {
      positions->colwise() += Eigen::Vector3d(start_positions.rowwise().mean() -
                                              positions->rowwise().mean());
    } else {
      MatchCentroidAndSize(start_positions, positions);
    }
    summary.final_W = energy.Evaluate(*positions);
  }
  MarkStallsAtSingularDiamonds(energy, fixed, options, *positions, &summary);
  if (constraints)
    ReportConstraints(energy, *constraints, *positions, &summary);
  return summary;
}

void MarkFalseConvergenceOfTheGradientEquations(SolveSummary* summary) {
  // Ceres' CONVERGENCE on |grad W|^2 / 2 also comes where its gradient
  // K grad W vanishes with grad W itself not zero (grad W in K's null
  // space): a minimum of |grad W|, not a critical point of W.  Measured on
  // a noisy 642-vertex icosphere: dogleg "converged" at W = 27.9.
  if (summary->termination != Termination::kConvergence ||
      summary->trace.empty())
    return;
  const double start = summary->trace.front().gradient_norm;
  double end = summary->trace.back().gradient_norm;
  for (const IterationRecord& r : summary->trace) {
    if (r.W == summary->final_W) end = r.gradient_norm;
  }
  if (end <= 1e-6 * start) return;
  summary->termination = Termination::kStalled;
  summary->message =
      "the gradient equations came to rest where |grad W| = " +
      std::to_string(end) + " (" + std::to_string(end / start) +
      " of the start) is not zero: a minimum of |grad W|, not of W; "
      "the chord residual can move on from here";
}

void MarkStallsAtSingularDiamonds(const WillmoreEnergy& energy,
                                  const std::vector<char>& fixed,
                                  const SolverOptions& options,
                                  const Eigen::Matrix3Xd& positions,
                                  SolveSummary* summary) {
  // At a cocircular diamond W has a kink: moving off it raises beta
  // linearly, and the gradient there is zero (the singular rule, or the
  // chord loss's quadratic guard).  Steps driven by the gradient then find
  // no descent and the solver "converges" although W > 0.  A zero energy
  // with cocircular diamonds (the cube) is a true minimum.
  if (summary->termination != Termination::kConvergence) return;
  if (summary->final_W <= 1e-9 * std::max(1.0, summary->initial_W)) return;
  // Only diamonds with a free vertex can hold a solver back.
  int singular = 0;
  DiamondAngleDerivative d;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    const std::array<int, 4>& c = term.diamond.cycle;
    if (fixed[c[0]] && fixed[c[1]] && fixed[c[2]] && fixed[c[3]]) continue;
    const Eigen::Vector3d p[4] = {positions.col(c[0]), positions.col(c[1]),
                                  positions.col(c[2]), positions.col(c[3])};
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleAndDerivative(points, energy.singular_sin_threshold(), &d);
    if (d.singular) ++singular;
  }
  if (singular == 0) return;
  summary->termination = Termination::kStalled;
  summary->message =
      SolverName(options.solver) + " came to rest with " +
      std::to_string(singular) +
      " diamonds at |sin beta| below the singular threshold, where W "
      "has a kink that gradient steps cannot pass; lm or dogleg with "
      "the chord residual can move past them";
}

}  // namespace willmore
