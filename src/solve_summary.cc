#include "willmore/solve_summary.h"

#include <glog/logging.h>

#include <cmath>
#include <limits>

namespace willmore {

ProgressTracker::ProgressTracker(const WillmoreEnergy& energy,
                                 const std::vector<char>& fixed,
                                 const StoppingRules& rules,
                                 SolveSummary* summary)
    : energy_(energy),
      fixed_(fixed),
      rules_(rules),
      summary_(summary),
      start_(std::chrono::steady_clock::now()),
      best_W_(std::numeric_limits<double>::infinity()) {}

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
  if (std::isfinite(W) && W < best_W_) {
    best_W_ = W;
    best_ = positions;
  }
  if (rules_.log_progress) {
    const int done = iteration;
    const double per_iteration = done > 0 ? record.wall_time / done : 0;
    const double left =
        per_iteration * std::max(0, rules_.max_iterations - done);
    LOG(INFO) << "iteration " << iteration << ": W " << W << ", |grad W| "
              << record.gradient_norm << ", step " << step
              << (accepted ? "" : " (rejected)") << ", " << record.wall_time
              << " s, at most " << left << " s left";
  }
  if (W <= rules_.target_W) {
    summary_->termination = "TARGET_REACHED";
    summary_->message = "W reached the target";
    return false;
  }
  if (rules_.interrupt != nullptr && rules_.interrupt->load()) {
    summary_->termination = "interrupted";
    summary_->message = "stopped by a signal";
    return false;
  }
  if (record.wall_time > rules_.max_time_seconds) {
    summary_->termination = "TIME_LIMIT";
    summary_->message = "the time limit was reached";
    return false;
  }
  return true;
}

void ProgressTracker::Finish(Eigen::Matrix3Xd* positions) {
  const double W = energy_.Evaluate(*positions);
  if (best_.cols() == positions->cols() && (!std::isfinite(W) || best_W_ < W)) {
    *positions = best_;
    summary_->restored_best_iterate = true;
  }
  summary_->final_W = energy_.Evaluate(*positions);
  summary_->total_time = Elapsed();
}

}  // namespace willmore
