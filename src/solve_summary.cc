#include "willmore/solve_summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "willmore/mesh_measures.h"

namespace willmore {

std::string ToString(Termination termination) {
  switch (termination) {
    case Termination::kNone:
      return "NONE";
    case Termination::kConvergence:
      return "CONVERGENCE";
    case Termination::kNoConvergence:
      return "NO_CONVERGENCE";
    case Termination::kFailure:
      return "FAILURE";
    case Termination::kTargetReached:
      return "TARGET_REACHED";
    case Termination::kTimeLimit:
      return "TIME_LIMIT";
    case Termination::kEdgeCollapse:
      return "EDGE_COLLAPSE";
    case Termination::kHandOver:
      return "HAND_OVER";
    case Termination::kStalled:
      return "STALLED";
    case Termination::kInterrupted:
      return "INTERRUPTED";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& out, Termination termination) {
  return out << ToString(termination);
}

ProgressTracker::ProgressTracker(const WillmoreEnergy& energy,
                                 const std::vector<char>& fixed,
                                 const StoppingRules& rules,
                                 SolveSummary* summary)
    : energy_(energy),
      fixed_(fixed),
      rules_(rules),
      summary_(summary),
      start_(std::chrono::steady_clock::now()),
      best_W_(std::numeric_limits<double>::infinity()) {
  if (rules_.min_edge_ratio > 0) {
    for (const auto& [a, b] : DiamondEdges(energy)) {
      if (!fixed_[a] || !fixed_[b]) edges_.emplace_back(a, b);
    }
  }
  if (rules_.min_angle > 0) {
    // The two triangles of each diamond (j, i, k) and (i, j, l) with a free
    // corner, each once.
    std::vector<std::array<int, 3>> triangles;
    for (const DiamondTerm& term : energy.diamond_terms()) {
      const Diamond& d = term.diamond;
      for (std::array<int, 3> t : {std::array<int, 3>{d.j(), d.i(), d.k()},
                                   std::array<int, 3>{d.i(), d.j(), d.l()}}) {
        if (fixed_[t[0]] && fixed_[t[1]] && fixed_[t[2]]) continue;
        std::sort(t.begin(), t.end());
        triangles.push_back(t);
      }
    }
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()),
                    triangles.end());
    triangles_.resize(3, triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t)
      triangles_.col(t) << triangles[t][0], triangles[t][1], triangles[t][2];
  }
}

double ProgressTracker::ShortestEdge(const Eigen::Matrix3Xd& positions) const {
  double shortest = std::numeric_limits<double>::infinity();
  for (auto [a, b] : edges_)
    shortest = std::min(shortest, (positions.col(a) - positions.col(b)).norm());
  return shortest;
}

double ProgressTracker::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start_)
      .count();
}

bool ProgressTracker::Record(int iteration, const Eigen::Matrix3Xd& positions,
                             double step, bool accepted, const double* known,
                             const double* known_gradient_norm) {
  double W, gradient_norm;
  if (known != nullptr) {
    W = known[0];
    gradient_norm = known[1];
  } else if (known_gradient_norm != nullptr) {
    W = energy_.Evaluate(positions);
    gradient_norm = *known_gradient_norm;
  } else {
    Eigen::Matrix3Xd gradient;
    W = energy_.Evaluate(positions, &gradient);
    for (int v = 0; v < gradient.cols(); ++v) {
      if (fixed_[v]) gradient.col(v).setZero();
    }
    gradient_norm = gradient.norm();
  }
  IterationRecord record;
  record.iteration = iteration;
  record.W = W;
  record.gradient_norm = gradient_norm;
  record.step = step;
  record.accepted = accepted;
  record.wall_time = Elapsed();
  summary_->trace.push_back(record);
  if (summary_->trace.size() == 1) summary_->initial_W = W;
  last_W_ = W;
  if (!edges_.empty()) {
    const double shortest = ShortestEdge(positions);
    if (initial_shortest_edge_ == 0) {
      initial_shortest_edge_ = shortest;
    } else if (shortest < rules_.min_edge_ratio * initial_shortest_edge_) {
      collapsed_ = true;
      char message[256];
      std::snprintf(message, sizeof(message),
                    "stopped before an edge at a free vertex collapsed: it "
                    "fell to %.3g, below %g of the shortest at the start "
                    "(%.3g); W does not see lengths (a smallest edge ratio "
                    "of 0 goes on)",
                    shortest, rules_.min_edge_ratio, initial_shortest_edge_);
      summary_->termination = Termination::kEdgeCollapse;
      summary_->message = message;
      return false;
    }
  }
  // Not at the start: a solve may begin on poor triangles.
  if (triangles_.cols() > 0 && summary_->trace.size() > 1) {
    const double smallest = SmallestTriangleAngle(positions, triangles_);
    if (smallest < rules_.min_angle) {
      collapsed_ = true;
      char message[256];
      std::snprintf(message, sizeof(message),
                    "stopped before a triangle at a free vertex degenerated: "
                    "its smallest angle fell to %.3g degrees, below %.3g",
                    smallest * 180 / M_PI, rules_.min_angle * 180 / M_PI);
      summary_->termination = Termination::kEdgeCollapse;
      summary_->message = message;
      return false;
    }
  }
  // Within roundoff of the best, a later iterate is as good (and Newton's
  // endgame there lowers |grad W|).
  if (std::isfinite(W) &&
      (W < best_W_ || (roundoff_ > 0 && W <= best_W_ + roundoff_))) {
    best_W_ = std::min(best_W_, W);
    best_ = positions;
  }
  if (rules_.on_progress) {
    ProgressUpdate update;
    update.record = record;
    const double per_iteration =
        iteration > 0 ? record.wall_time / iteration : 0;
    update.seconds_left =
        per_iteration * std::max(0, rules_.max_iterations - iteration);
    rules_.on_progress(update);
  }
  const size_t records = summary_->trace.size();
  if (rules_.progress_window > 0 &&
      records > static_cast<size_t>(rules_.progress_window)) {
    // Against the decrease so far, not W itself: W holds a constant from
    // the held surroundings (the whole mesh's, or a solve region's).
    const double before =
        summary_->trace[records - 1 - rules_.progress_window].W;
    const double so_far = summary_->trace.front().W - W;
    if (so_far > 0 && before - W < rules_.progress_tolerance * so_far) {
      summary_->termination = Termination::kConvergence;
      char message[192];
      std::snprintf(message, sizeof(message),
                    "the last %d iterations lowered W by less than %g of "
                    "its decrease so far",
                    rules_.progress_window, rules_.progress_tolerance);
      summary_->message = message;
      return false;
    }
  }
  if (W <= rules_.target_W) {
    summary_->termination = Termination::kTargetReached;
    summary_->message = "W reached the target";
    return false;
  }
  if (rules_.hand_over && rules_.hand_over(summary_->trace, positions)) {
    summary_->termination = Termination::kHandOver;
    summary_->message = "handed over to the next stage";
    return false;
  }
  if (rules_.interrupt != nullptr && rules_.interrupt->load()) {
    summary_->termination = Termination::kInterrupted;
    summary_->message = "stopped by a signal";
    return false;
  }
  if (record.wall_time > rules_.max_time_seconds) {
    summary_->termination = Termination::kTimeLimit;
    summary_->message = "the time limit was reached";
    return false;
  }
  return true;
}

void ProgressTracker::Finish(Eigen::Matrix3Xd* positions) {
  const double W = energy_.Evaluate(*positions);
  if (best_.cols() == positions->cols() &&
      (collapsed_ || !std::isfinite(W) || best_W_ + roundoff_ < W)) {
    *positions = best_;
    summary_->restored_best_iterate = true;
  }
  summary_->final_W = energy_.Evaluate(*positions);
  summary_->total_time = Elapsed();
}

void AppendStage(const SolveSummary& stage, SolveSummary* total) {
  const int offset =
      total->trace.empty() ? 0 : total->trace.back().iteration + 1;
  const double elapsed = total->total_time;
  for (IterationRecord record : stage.trace) {
    record.iteration += offset;
    record.wall_time += elapsed;
    total->trace.push_back(record);
  }
  for (SolveStage inner : stage.stages) {
    inner.first_iteration += offset;
    total->stages.push_back(inner);
  }
  total->termination = stage.termination;
  total->message = stage.message;
  AddEvaluationCounts(stage, total);
  total->total_time += stage.total_time;
  total->constraints = stage.constraints;
}

void AddEvaluationCounts(const SolveSummary& part, SolveSummary* total) {
  total->residual_evaluations += part.residual_evaluations;
  total->jacobian_evaluations += part.jacobian_evaluations;
  total->evaluation_time += part.evaluation_time;
  total->linear_solver_time += part.linear_solver_time;
}

StoppingRules NextStageRules(const StoppingRules& rules,
                             const SolveSummary& total) {
  StoppingRules next = rules;
  next.max_time_seconds = rules.max_time_seconds - total.total_time;
  if (rules.on_progress) {
    const int offset =
        total.trace.empty() ? 0 : total.trace.back().iteration + 1;
    next.on_progress = [on_progress = rules.on_progress, offset,
                        elapsed =
                            total.total_time](const ProgressUpdate& update) {
      ProgressUpdate shifted = update;
      shifted.record.iteration += offset;
      shifted.record.wall_time += elapsed;
      on_progress(shifted);
    };
  }
  return next;
}

}  // namespace willmore
