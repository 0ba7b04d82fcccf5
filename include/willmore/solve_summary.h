// What a minimisation or a flow reports, and the bookkeeping every solver
// shares: the trace, the best iterate, the stopping rules and the progress
// callback.
//
// W in the trace is always recomputed from the positions, never taken from
// a solver's cost.  The best iterate is kept because Ceres 2.1 writes back
// the initial parameters when a solve ends in FAILURE.
#ifndef WILLMORE_SOLVE_SUMMARY_H_
#define WILLMORE_SOLVE_SUMMARY_H_

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "willmore/surface_constraints.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct IterationRecord {
  int iteration = 0;
  double W = 0;
  double gradient_norm = 0;  // |grad W| over the free vertices
  double step = 0;           // step size, trust-region radius or dt
  bool accepted = true;
  double wall_time = 0;  // seconds since the start
};

// How a solve ended.  ToString gives the word of the JSON reports.
enum class Termination {
  kNone,           // not set yet
  kConvergence,    // CONVERGENCE: a tolerance or the progress rule
  kNoConvergence,  // NO_CONVERGENCE: the iteration limit
  kFailure,        // FAILURE: the solver could not go on
  kTargetReached,  // TARGET_REACHED: W reached StoppingRules::target_W
  kTimeLimit,      // TIME_LIMIT
  kEdgeCollapse,   // EDGE_COLLAPSE: the collapse guard (the best iterate)
  kStalled,        // STALLED: at rest on singular diamonds (minimizer.h)
  kInterrupted,    // INTERRUPTED: a signal or the caller's flag
  // HAND_OVER: StoppingRules::hand_over ended a stage of a staged solve for
  // the next one to go on; never the ending of a whole solve.
  kHandOver,
};

std::string ToString(Termination termination);
std::ostream& operator<<(std::ostream& out, Termination termination);

// One stage of a staged solve: the solver that ran it and the first record
// of the trace it wrote (its start state).
struct SolveStage {
  std::string solver;
  int first_iteration = 0;
};

struct SolveSummary {
  std::vector<IterationRecord> trace;
  // The solvers in turn, for a staged solve that changes solver on the way
  // (lm and dogleg handing over to newton, minimizer.h); empty otherwise.
  std::vector<SolveStage> stages;
  Termination termination = Termination::kNone;
  std::string message;
  double initial_W = 0;
  double final_W = 0;
  bool restored_best_iterate = false;
  int residual_evaluations = 0;
  int jacobian_evaluations = 0;
  double evaluation_time = 0;
  double linear_solver_time = 0;
  double total_time = 0;
  // Under area or volume constraints: their values at the result and the
  // multipliers (pressure and tension).
  std::optional<ConstraintReport> constraints;
};

// Appends a later stage of a staged solve (continuations, relaxation
// rounds) to `total`: its records numbered on after total's last and timed
// from total's elapsed time, its stages numbered on likewise, its counts and
// times added, and its termination, message and constraint report taken.
// initial_W and final_W are left to the caller.
void AppendStage(const SolveSummary& stage, SolveSummary* total);

// Adds `part`'s evaluation counts and their times to `total` (AppendStage's
// counts, for a solve inside one step of another, whose records stay its
// own).
void AddEvaluationCounts(const SolveSummary& part, SolveSummary* total);

// What StoppingRules::on_progress hears after each record.
struct ProgressUpdate {
  IterationRecord record;  // the iteration, W, |grad W|, step and time
  // The time the remaining iterations would take at the pace so far: an
  // upper bound, since most solves stop early.
  double seconds_left = 0;
};

// The floor under which a triangle at a free vertex counts as degenerating:
// this fraction of the smallest angle there at the start.  Minimisation's
// relaxation rounds end at it (tangential_relaxation.h), the fill's fairing
// over free positions hands over to the fairing along the normals at it
// (fill_holes.h), and the restoration benchmarks hold their results to it.
constexpr double kSoundAngleFraction = 0.5;

// Stopping rules shared by all solvers.
struct StoppingRules {
  int max_iterations = 200;
  double max_time_seconds = 1e30;
  // Stop as soon as W <= target_W.
  double target_W = -1e300;
  // Stop before an edge at a free vertex becomes shorter than this fraction
  // of the shortest such edge at the start (0: never).  W sees circles, not
  // lengths, and some meshes lower it by shrinking an edge to nothing (a
  // hole of the elephant under fill: from 3.9e-3 to 5.5e-7 in 200
  // iterations); the iterate before the one that crossed the line is kept,
  // with termination EDGE_COLLAPSE.
  double min_edge_ratio = 0.01;
  // Stop before a triangle at a free vertex gets an angle below this, in
  // radians (0: never), likewise keeping the iterate before, with
  // termination EDGE_COLLAPSE: the degeneration guard that the relaxation
  // rounds of a minimisation hand over at (tangential_relaxation.h).
  double min_angle = 0;
  // Stop with CONVERGENCE when the last progress_window records lowered W
  // by less than progress_tolerance of its decrease since the first record
  // (0: never): progress that has turned to crawling, as on cocircular
  // diamonds, where |grad W| stays large at W's kinks (the shark's fill:
  // W 4350.88 to 4098.43 in 100 iterations, then 0.56 more in the next
  // 100, |grad W| 600-700 throughout).
  int progress_window = 0;
  double progress_tolerance = 1e-3;
  // Set from a signal handler to stop at the next iteration boundary.
  const std::atomic<bool>* interrupt = nullptr;
  // Called after every record, the first one included (empty: nothing is
  // reported).  The library prints nothing itself: the front end decides
  // how often and where (the command line shows a line in place on a
  // terminal and a line a second in a log).
  std::function<void(const ProgressUpdate&)> on_progress;
  // Called after every record with the trace so far and the iterate; true
  // ends the solve there with HAND_OVER (empty: never), so that a staged
  // solve's next stage goes on from it.
  std::function<bool(const std::vector<IterationRecord>& trace,
                     const Eigen::Matrix3Xd& positions)>
      hand_over;
};

// The rules for the next stage of a staged solve after `total`: the time
// left of rules.max_time_seconds, and on_progress hearing the iterations
// and times numbered on (as AppendStage records them).
StoppingRules NextStageRules(const StoppingRules& rules,
                             const SolveSummary& total);

class ProgressTracker {
 public:
  ProgressTracker(const WillmoreEnergy& energy, const std::vector<char>& fixed,
                  const StoppingRules& rules, SolveSummary* summary);

  // Records the state `positions` after `iteration`; false when a stopping
  // rule says to stop (the termination is then set).
  // A caller whose solver evaluated this very energy at `positions` may
  // pass W and |grad W| (`known`, two numbers) to spare the re-evaluation;
  // one that knows only |grad W| (its cost is W up to a constant) passes
  // `known_gradient_norm`, and W alone is recomputed.
  bool Record(int iteration, const Eigen::Matrix3Xd& positions, double step,
              bool accepted, const double* known = nullptr,
              const double* known_gradient_norm = nullptr);
  // W and |grad W| of the last record.
  double last_W() const { return last_W_; }
  // The collapse guard's yardstick: the shortest edge with a free end at
  // the first record, unless set before it (a resumed flow passes the one
  // its checkpoint kept; 0 leaves it to the first record).
  double reference_edge() const { return initial_shortest_edge_; }
  void set_reference_edge(double length) { initial_shortest_edge_ = length; }
  // W's roundoff: a record within it of the best becomes the best, and
  // Finish restores the best only if it beats the result by more (0 by
  // default: the lowest W wins).
  void set_roundoff(double roundoff) { roundoff_ = roundoff; }
  // Puts the best recorded iterate into `positions` if it beats them.
  void Finish(Eigen::Matrix3Xd* positions);
  double Elapsed() const;

 private:
  const WillmoreEnergy& energy_;
  const std::vector<char>& fixed_;
  StoppingRules rules_;
  SolveSummary* summary_;
  std::chrono::steady_clock::time_point start_;
  // The shortest of `edges_` at `positions`.
  double ShortestEdge(const Eigen::Matrix3Xd& positions) const;
  // The triangles with a free corner, for StoppingRules::min_angle.
  Eigen::Matrix3Xi triangles_;

  Eigen::Matrix3Xd best_;
  double best_W_;
  double roundoff_ = 0;
  double last_W_ = 0;
  // The edges with a free end (only for min_edge_ratio > 0), the shortest
  // of them at the first record, and whether a later one fell below.
  std::vector<std::pair<int, int>> edges_;
  double initial_shortest_edge_ = 0;
  bool collapsed_ = false;
};

}  // namespace willmore

#endif  // WILLMORE_SOLVE_SUMMARY_H_
