#include "willmore/flow.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "bilaplace_preconditioner.h"
#include "ceres_driver.h"
#include "willmore/errors.h"
#include "willmore/mesh_measures.h"
#include "willmore/solve_summary.h"
#include "willmore/tangential_relaxation.h"

namespace willmore {

std::string IntegratorName(Integrator integrator) {
  switch (integrator) {
    case Integrator::kBackwardEuler:
      return "backward-euler";
    case Integrator::kSemiImplicit:
      return "semi-implicit";
    case Integrator::kForwardEuler:
      return "forward-euler";
    case Integrator::kPreconditionedGradient:
      return "preconditioned-gradient";
  }
  return "?";
}

bool ParseIntegrator(const std::string& text, Integrator* integrator) {
  for (Integrator i :
       {Integrator::kBackwardEuler, Integrator::kSemiImplicit,
        Integrator::kForwardEuler, Integrator::kPreconditionedGradient}) {
    if (text == IntegratorName(i)) {
      *integrator = i;
      return true;
    }
  }
  return false;
}

SolveSummary Flow(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                  const FlowOptions& options, const StoppingRules& rules,
                  Eigen::Matrix3Xd* positions) {
  // The options' checks before any work.
  if (options.relax_iterations < 0)
    throw OptionsError("the relaxation rounds must be >= 0");
  if (!(options.relax_below >= 0))
    throw OptionsError("the relaxation's angle fraction must be >= 0");
  const bool relaxing =
      options.relax_triangles != nullptr && options.relax_iterations > 0;
  if (relaxing && options.relax_triangles->size() > 0 &&
      options.relax_triangles->maxCoeff() >= positions->cols())
    throw OptionsError(
        "the relaxation's triangles name vertices past the mesh");
  // The relaxation's yardstick: the input's smallest angle at a free vertex.
  const double input_angle =
      relaxing
          ? SmallestTriangleAngle(*positions, *options.relax_triangles, fixed)
          : 0;
  SolveSummary summary;
  ProgressTracker tracker(energy, fixed, rules, &summary);
  double dt = options.dt;
  std::unique_ptr<SemiImplicitStepper> stepper;
  if (options.integrator == Integrator::kSemiImplicit ||
      options.integrator == Integrator::kForwardEuler) {
    stepper = std::make_unique<SemiImplicitStepper>(
        energy, fixed, options.solver.semi_implicit_solver);
    if (options.constraints) {
      const ConstraintProjector* constraints = options.constraints;
      stepper->set_gradient_filter(
          [constraints](const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd* g) {
            constraints->ProjectGradient(x, g);
          });
    }
  }
  if (options.constraints && !options.constraints->Project(positions)) {
    throw SolverError(
        "the prescribed area and volume could not be reached from the input "
        "by projection (50 Gauss-Newton steps)");
  }
  // The preconditioned gradient flow: A factorised once.
  std::vector<int> free_vertices;
  for (int v = 0; v < positions->cols(); ++v) {
    if (!fixed[v]) free_vertices.push_back(v);
  }
  std::unique_ptr<BiLaplacePreconditioner> preconditioner;
  if (options.integrator == Integrator::kPreconditionedGradient) {
    preconditioner = std::make_unique<BiLaplacePreconditioner>(
        static_cast<int>(positions->cols()), DiamondEdges(energy),
        free_vertices, /*identity=*/1, /*weight=*/options.metric_strength,
        /*shift=*/0);
    if (!preconditioner->ok())
      throw SolverError("the bi-Laplace preconditioner is singular");
  }

  // Backward Euler: one Problem for the whole flow; the proximal terms read
  // `target` and `dt` through pointers.
  Eigen::Matrix3Xd target = *positions;
  std::unique_ptr<WillmoreProblem> problem;
  // The fill-reducing order, computed once for the whole flow.
  ceres::Solver::Options ordered;
  if (options.integrator == Integrator::kBackwardEuler) {
    if (!IsCeresProblemSolver(options.solver.solver)) {
      throw OptionsError(
          "backward Euler needs a trust-region or line-search solver, not " +
          SolverName(options.solver.solver));
    }
    if (options.solver.residual == ResidualForm::kGradient) {
      throw OptionsError(
          "backward Euler takes the chord or angle residual, not the "
          "gradient equations");
    }
    problem = std::make_unique<WillmoreProblem>(
        energy, fixed, options.solver.residual, positions);
    problem->AddProximalTerms(&target, &dt);
    ordered = CeresSolverOptions(options.solver, options.inner_iterations);
    SetFillReducingOrdering(energy, fixed, options.solver.residual, positions,
                            &ordered);
  }

  int first_step = 1;
  int consecutive_rejections = 0;
  int accepted_steps = 0;
  if (options.resume != nullptr) {
    first_step = options.resume->step + 1;
    consecutive_rejections = options.resume->consecutive_rejections;
    accepted_steps = options.resume->accepted_steps;
    dt = options.resume->dt;
    tracker.set_reference_edge(options.resume->reference_edge);
  }
  if (!tracker.Record(first_step - 1, *positions, dt, true)) {
    tracker.Finish(positions);
    return summary;
  }
  double W = tracker.last_W();
  Eigen::Matrix3Xd candidate;
  FlowState state{first_step - 1, accepted_steps, consecutive_rejections, dt,
                  tracker.reference_edge()};
  // Whether a step that does not lower W is rejected and retried smaller.
  const bool controlled = options.adaptive_dt || options.step_control;
  // Whether the relaxation has run: from then on, backward Euler's steps
  // end at the angle floor.
  bool relaxed_once = false;
  for (int step = first_step; step <= rules.max_iterations; ++step) {
    const double step_dt = dt;
    bool ok = true;
    bool at_floor = false;
    switch (options.integrator) {
      case Integrator::kSemiImplicit:
        ok = stepper->Step(*positions, dt, &candidate,
                           &summary.linear_solver_time);
        break;
      case Integrator::kForwardEuler:
        stepper->ExplicitStep(*positions, dt, &candidate);
        break;
      case Integrator::kPreconditionedGradient: {
        Eigen::Matrix3Xd gradient;
        energy.Evaluate(*positions, &gradient);
        if (options.constraints)
          options.constraints->ProjectGradient(*positions, &gradient);
        const int n = static_cast<int>(free_vertices.size());
        Eigen::MatrixXd g(n, 3);
        for (int i = 0; i < n; ++i)
          g.row(i) = gradient.col(free_vertices[i]).transpose();
        const auto start = std::chrono::steady_clock::now();
        const Eigen::MatrixXd direction = preconditioner->FromPreconditioned(
            preconditioner->GradientToPreconditioned(g));
        summary.linear_solver_time +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          start)
                .count();
        candidate = *positions;
        for (int i = 0; i < n; ++i) {
          candidate.col(free_vertices[i]) -= dt * direction.row(i).transpose();
        }
        // With nothing held, each step keeps the centroid and size: W is
        // invariant under similarities, so this only stops a drift along
        // them.
        if (n == positions->cols() && !options.constraints)
          MatchCentroidAndSize(*positions, &candidate);
        break;
      }
      case Integrator::kBackwardEuler: {
        target = *positions;
        SolverOptions inner = options.solver;
        inner.function_tolerance = options.inner_function_tolerance;
        ceres::Solver::Options ceres_options =
            CeresSolverOptions(inner, options.inner_iterations);
        ceres_options.linear_solver_ordering = ordered.linear_solver_ordering;
        // The step's inner solve stops with the flow's time limit.
        ceres_options.max_solver_time_in_seconds = std::max(
            1e-3, std::min(ceres_options.max_solver_time_in_seconds,
                           rules.max_time_seconds - tracker.Elapsed()));
        if (relaxing && relaxed_once) {
          // Each step is nearly a minimisation, and one step can thin
          // triangles past what the relaxation between steps restores (the
          // elephant ended at the collapse guard after 16 steps, 0.84
          // degrees against the input's 30.0): the inner solve ends where
          // a triangle at a free vertex would fall below kSoundAngleFraction
          // of the input's smallest angle, or an edge would collapse, at
          // the iterate before, and the relaxation follows.
          StoppingRules inner_rules;
          inner_rules.max_iterations = options.inner_iterations;
          inner_rules.min_edge_ratio = rules.min_edge_ratio;
          inner_rules.min_angle = kSoundAngleFraction * input_angle;
          SolveSummary inner_summary;
          ProgressTracker inner(energy, fixed, inner_rules, &inner_summary);
          SolveWithCeres(ceres_options, &problem->problem(), positions, &inner,
                         &inner_summary);
          if (inner_summary.termination == Termination::kEdgeCollapse) {
            inner.Finish(positions);
            at_floor = true;
          }
          AddEvaluationCounts(inner_summary, &summary);
        } else {
          SolveWithCeres(ceres_options, &problem->problem(), positions, nullptr,
                         &summary);
        }
        candidate = *positions;
        *positions = target;
        break;
      }
    }
    // Back onto the constraints; a step that cannot be projected fails.
    if (ok && options.constraints)
      ok = candidate.allFinite() && options.constraints->Project(&candidate);
    const double candidate_W = ok ? energy.Evaluate(candidate)
                                  : std::numeric_limits<double>::infinity();
    ok = ok && std::isfinite(candidate_W) && candidate.allFinite();
    // A step that ended at the angle floor is taken if it did not raise W
    // (it may have stopped at its start), so that the relaxation follows.
    const bool accepted = ok && (!controlled || candidate_W < W ||
                                 (at_floor && candidate_W <= W));
    double decrease = 0;
    if (accepted) {
      *positions = candidate;
      decrease = W - candidate_W;
      W = candidate_W;
      if (relaxing &&
          (at_floor ||
           SmallestTriangleAngle(*positions, *options.relax_triangles, fixed) <
               options.relax_below * input_angle)) {
        RelaxTangentially(*options.relax_triangles, fixed,
                          options.relax_iterations, /*step=*/0.5, positions);
        relaxed_once = true;
        if (options.constraints) options.constraints->Project(positions);
        W = energy.Evaluate(*positions);
      }
      consecutive_rejections = 0;
      ++accepted_steps;
      if (options.adaptive_dt) {
        dt *= 2;
      } else if (options.step_control) {
        dt = std::min(2 * dt, options.dt);
      }
    } else {
      ++consecutive_rejections;
      if (controlled) dt /= 4;
    }
    state = FlowState{step, accepted_steps, consecutive_rejections, dt,
                      tracker.reference_edge()};
    if (options.checkpoint && options.checkpoint_every > 0 &&
        step % options.checkpoint_every == 0) {
      options.checkpoint(state, *positions);
    }
    if (!tracker.Record(step, *positions, step_dt, accepted)) break;
    if (!ok && !controlled) {
      summary.termination = Termination::kFailure;
      summary.message =
          "the step failed (non-finite result or failed linear solve)";
      break;
    }
    // A flow whose trial steps change W only at roundoff level has reached
    // a steady state, even though they no longer lower it.
    if (!accepted && ok &&
        candidate_W - W <= 1e-13 * std::max(summary.initial_W, 1.0) &&
        consecutive_rejections >= 3) {
      summary.termination = Termination::kConvergence;
      summary.message = "W is at roundoff level (steady state)";
      break;
    }
    if (consecutive_rejections >= 30) {
      summary.termination = Termination::kFailure;
      summary.message =
          "30 rejected steps in a row; dt fell to " + std::to_string(dt);
      break;
    }
    if (accepted && options.snapshot && options.snapshot_every > 0 &&
        accepted_steps % options.snapshot_every == 0) {
      options.snapshot(step, *positions);
    }
    if (accepted && options.steady_state_tolerance > 0 &&
        decrease <= options.steady_state_tolerance * std::max(W, 1e-300)) {
      summary.termination = Termination::kConvergence;
      summary.message = "W stopped decreasing (steady state)";
      break;
    }
  }
  // A flow stopped by a signal leaves a checkpoint of where it stood.
  if (summary.termination == Termination::kInterrupted && options.checkpoint) {
    options.checkpoint(state, *positions);
  }
  if (summary.termination == Termination::kNone) {
    summary.termination = Termination::kNoConvergence;
    summary.message =
        "completed " + std::to_string(rules.max_iterations) + " steps";
  }
  tracker.Finish(positions);
  if (options.constraints) {
    Eigen::Matrix3Xd gradient;
    energy.Evaluate(*positions, &gradient);
    summary.constraints = options.constraints->Report(*positions, gradient);
  }
  return summary;
}

}  // namespace willmore
