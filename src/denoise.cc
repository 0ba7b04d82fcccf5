#include "willmore/denoise.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "willmore/edge_flips.h"
#include "willmore/mesh_measures.h"
#include "willmore/solve_region.h"
#include "willmore/tangential_relaxation.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

// F of denoise.h over the free vertices.  Each vertex moves in the frame
// (n, t1, t2) of its normal: one parameter (along n) when the tangential
// stiffness is infinite, else three, the data term's tangential part
// weighted by the stiffness.
class DenoisingObjective : public ceres::FirstOrderFunction {
 public:
  DenoisingObjective(const WillmoreEnergy& energy, std::vector<int> free,
                     const Eigen::Matrix3Xd& noisy,
                     const Eigen::Matrix3Xd& base,
                     const Eigen::Matrix3Xd& normals,
                     const Eigen::VectorXd& weights, double tau, double unit,
                     double tangential_stiffness,
                     const Eigen::Matrix3Xi& triangles,
                     const Eigen::Matrix3Xd& reference_normals,
                     double orientation_weight, double orientation_floor)
      : energy_(energy),
        free_(std::move(free)),
        noisy_(noisy),
        base_(base),
        weights_(weights),
        inverse_tau_(1 / tau),
        unit_(unit),
        tangential_stiffness_(tangential_stiffness),
        per_vertex_(std::isinf(tangential_stiffness) ? 1 : 3),
        scratch_(base) {
    // The faces at a free vertex, each with its reference normal (the
    // mean of its corners' vertex normals) and its double area at the base.
    if (orientation_weight > 0) {
      orientation_weight_ = orientation_weight;
      orientation_floor_ = orientation_floor;
      std::vector<char> is_free(base.cols(), 0);
      for (int v : free_) is_free[v] = 1;
      for (int t = 0; t < triangles.cols(); ++t) {
        const int a = triangles(0, t), b = triangles(1, t), c = triangles(2, t);
        if (!is_free[a] && !is_free[b] && !is_free[c]) continue;
        const Eigen::Vector3d reference =
            (reference_normals.col(a) + reference_normals.col(b) +
             reference_normals.col(c))
                .normalized();
        const double area2 =
            (base.col(b) - base.col(a)).cross(base.col(c) - base.col(a)).norm();
        if (!(area2 > 0) || !reference.allFinite()) continue;
        faces_.push_back({a, b, c});
        references_.push_back(reference);
        double_areas_.push_back(area2);
      }
    }
    frames_.resize(free_.size());
    for (size_t i = 0; i < free_.size(); ++i) {
      const Eigen::Vector3d n = normals.col(free_[i]);
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      int smallest = 0;
      n.cwiseAbs().minCoeff(&smallest);
      axis[smallest] = 1;
      const Eigen::Vector3d t1 = n.cross(axis).normalized();
      frames_[i].col(0) = n;
      frames_[i].col(1) = t1;
      frames_[i].col(2) = n.cross(t1);
    }
  }

  int NumParameters() const override {
    return static_cast<int>(free_.size()) * per_vertex_;
  }

  // x = base + unit (frame) s at the free vertices.
  void Scatter(const double* s, Eigen::Matrix3Xd* x) const {
    for (size_t i = 0; i < free_.size(); ++i) {
      Eigen::Vector3d step = frames_[i].col(0) * s[per_vertex_ * i];
      if (per_vertex_ == 3) {
        step +=
            frames_[i].col(1) * s[3 * i + 1] + frames_[i].col(2) * s[3 * i + 2];
      }
      x->col(free_[i]) = base_.col(free_[i]) + unit_ * step;
    }
  }

  bool Evaluate(const double* s, double* cost,
                double* gradient) const override {
    Scatter(s, &scratch_);
    const double W =
        energy_.Evaluate(scratch_, gradient ? &gradient_ : nullptr);
    double data = 0, W_gradient_squared = 0;
    // A face whose area vector has turned from its reference normal, so
    // that its projected area is below orientation_floor_ of its base area,
    // pays orientation_weight_ (floor - projected)^2: W sees circles, and
    // a thin triangle's apex crossing its base is a smooth move for them.
    double turned = 0;
    if (!faces_.empty() && gradient)
      penalty_gradient_.setZero(3, scratch_.cols());
    for (size_t f = 0; f < faces_.size(); ++f) {
      const auto& [a, b, c] = faces_[f];
      const Eigen::Vector3d pa = scratch_.col(a), pb = scratch_.col(b),
                            pc = scratch_.col(c);
      const Eigen::Vector3d& r = references_[f];
      const double projected =
          (pb - pa).cross(pc - pa).dot(r) / double_areas_[f];
      const double gap = orientation_floor_ - projected;
      if (gap <= 0) continue;
      turned += orientation_weight_ * gap * gap;
      if (!gradient) continue;
      const double d = -2 * orientation_weight_ * gap / double_areas_[f];
      penalty_gradient_.col(a) += d * r.cross(pc - pb);
      penalty_gradient_.col(b) += d * r.cross(pa - pc);
      penalty_gradient_.col(c) += d * r.cross(pb - pa);
    }
    for (size_t i = 0; i < free_.size(); ++i) {
      const int v = free_[i];
      Eigen::Vector3d d = scratch_.col(v) - noisy_.col(v);
      const double w = weights_[v] * inverse_tau_;
      // P d, P = n n^T + stiffness (I - n n^T) with tangential motion;
      // without it d is along n (or, anchored to the input, the identity
      // keeps the whole distance).
      Eigen::Vector3d Pd = d;
      if (per_vertex_ == 3) {
        const Eigen::Vector3d n = frames_[i].col(0);
        const double along = n.dot(d);
        Pd = along * n + tangential_stiffness_ * (d - along * n);
      }
      data += 0.5 * w * d.dot(Pd);
      if (!gradient) continue;
      const Eigen::Vector3d g = gradient_.col(v);
      W_gradient_squared += g.squaredNorm();
      Eigen::Vector3d total = g + w * Pd;
      if (!faces_.empty()) total += penalty_gradient_.col(v);
      for (int k = 0; k < per_vertex_; ++k)
        gradient[per_vertex_ * i + k] = unit_ * frames_[i].col(k).dot(total);
    }
    *cost = W + data + turned;
    if (gradient) {
      // Kept for the trace: W and |grad W| where the solver last looked,
      // which is where it stands when it calls back after a line search.
      last_.assign(s, s + NumParameters());
      last_W_ = W;
      last_W_gradient_norm_ = std::sqrt(W_gradient_squared);
    }
    return std::isfinite(*cost);
  }

  // W and |grad W| at s, if s is where the gradient was last evaluated.
  bool Known(const double* s, double* W, double* gradient_norm) const {
    if (last_.size() != static_cast<size_t>(NumParameters()) ||
        std::memcmp(last_.data(), s, last_.size() * sizeof(double)) != 0) {
      return false;
    }
    *W = last_W_;
    *gradient_norm = last_W_gradient_norm_;
    return true;
  }

 private:
  const WillmoreEnergy& energy_;
  std::vector<int> free_;
  const Eigen::Matrix3Xd& noisy_;
  const Eigen::Matrix3Xd& base_;
  const Eigen::VectorXd& weights_;
  double inverse_tau_;
  // The parameters are offsets in this unit (the median edge), so that
  // LBFGS takes the same steps on a scaled copy of the mesh.
  double unit_;
  double tangential_stiffness_;
  int per_vertex_;
  std::vector<Eigen::Matrix3d> frames_;
  double orientation_weight_ = 0, orientation_floor_ = 0;
  std::vector<std::array<int, 3>> faces_;
  std::vector<Eigen::Vector3d> references_;
  std::vector<double> double_areas_;
  mutable Eigen::Matrix3Xd penalty_gradient_;
  mutable Eigen::Matrix3Xd scratch_;
  mutable Eigen::Matrix3Xd gradient_;
  mutable std::vector<double> last_;
  mutable double last_W_ = 0, last_W_gradient_norm_ = 0;
};

// Appends W's trace and applies the stopping rules that make sense for a
// single denoising step (a signal, the time limit).
class DenoisingCallback : public ceres::IterationCallback {
 public:
  DenoisingCallback(const DenoisingObjective& objective,
                    const WillmoreEnergy& energy, const double* parameters,
                    const Eigen::Matrix3Xd& base, const StoppingRules& rules,
                    int first_iteration,
                    std::chrono::steady_clock::time_point start,
                    SolveSummary* summary)
      : objective_(objective),
        energy_(energy),
        parameters_(parameters),
        base_(base),
        rules_(rules),
        first_iteration_(first_iteration),
        start_(start),
        summary_(summary) {}

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& s) override {
    IterationRecord record;
    record.iteration = first_iteration_ + s.iteration;
    if (!objective_.Known(parameters_, &record.W, &record.gradient_norm)) {
      Eigen::Matrix3Xd x = base_;
      objective_.Scatter(parameters_, &x);
      record.W = energy_.Evaluate(x);
      record.gradient_norm = 0;
    }
    record.step = s.step_size;
    record.accepted = true;
    record.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
    // Each solve after the first starts where the last one ended.
    if (s.iteration > 0 || summary_->trace.empty())
      summary_->trace.push_back(record);
    if (rules_.interrupt != nullptr && rules_.interrupt->load()) {
      summary_->termination = Termination::kInterrupted;
      summary_->message = "stopped by a signal";
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (record.wall_time > rules_.max_time_seconds) {
      summary_->termination = Termination::kTimeLimit;
      summary_->message = "the time limit was reached";
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const DenoisingObjective& objective_;
  const WillmoreEnergy& energy_;
  const double* parameters_;
  const Eigen::Matrix3Xd& base_;
  const StoppingRules& rules_;
  int first_iteration_;
  std::chrono::steady_clock::time_point start_;
  SolveSummary* summary_;
};

double MedianEdgeLength(const Eigen::Matrix3Xd& positions,
                        const Eigen::Matrix3Xi& triangles) {
  return SummarizeEdgeLengths(positions, triangles).median;
}

}  // namespace

bool ValidateDenoiseOptions(const DenoiseOptions& options, std::string* why) {
  if (!(options.scale >= 0) || !std::isfinite(options.scale)) {
    *why = "the denoising scale must be a number of edge lengths >= 0";
  } else if (!(options.noise >= 0) || !std::isfinite(options.noise)) {
    *why = "the noise level must be a number of edge lengths >= 0";
  } else if (!(options.discrepancy > 0) ||
             !std::isfinite(options.discrepancy)) {
    *why = "the discrepancy factor must be > 0";
  } else if (!(options.first_step > 0) || !std::isfinite(options.first_step)) {
    *why = "the first step must be > 0 edge lengths";
  } else if (!(options.tangential_stiffness > 0)) {
    *why = "the tangential stiffness must be > 0 (inf: normal motion only)";
  } else if (options.max_steps <= 0) {
    *why = "the number of denoising steps must be > 0";
  } else if (options.steps <= 0) {
    *why = "the number of denoising steps must be > 0";
  } else if (options.max_iterations <= 0) {
    *why = "the iteration limit of a denoising solve must be > 0";
  } else if (!(options.function_tolerance > 0)) {
    *why = "the function tolerance must be > 0";
  } else if (options.lbfgs_rank <= 0) {
    *why = "the LBFGS rank must be > 0";
  } else if (!(options.orientation_weight >= 0) ||
             !std::isfinite(options.orientation_weight)) {
    *why = "the orientation weight must be >= 0";
  } else if (!(options.orientation_floor >= 0 &&
               options.orientation_floor < 1)) {
    *why = "the orientation floor must be in [0, 1)";
  } else if (options.reference_smoothing < 0) {
    *why = "the reference normals' smoothing rounds must be >= 0";
  } else if (!(options.flip_tolerance >= 0) ||
             !std::isfinite(options.flip_tolerance)) {
    *why = "the edge flips' tolerance must be >= 0 radians";
  } else if (options.flip_smoothing < 0) {
    *why = "the edge flips' smoothing rounds must be >= 0";
  } else if (options.relaxation_steps < 0) {
    *why = "the tangential relaxation's steps must be >= 0";
  } else if (options.input_relaxation_steps < 0) {
    *why = "the input's tangential relaxation steps must be >= 0";
  } else {
    return true;
  }
  return false;
}

namespace {

// One backward-Euler step of time tau from `base` along its normals,
// anchored to `anchor`; returns false when the solve was stopped or failed
// (the termination is then set).
bool BackwardEulerStep(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xi& triangles,
    const std::vector<int>& free, const Eigen::VectorXd& weights,
    const DenoiseOptions& options, const StoppingRules& rules, double tau,
    const Eigen::Matrix3Xd& anchor, std::chrono::steady_clock::time_point start,
    const Eigen::Matrix3Xd& reference_normals, Eigen::Matrix3Xd* base,
    DenoiseSummary* result) {
  SolveSummary& summary = result->solve;
  const Eigen::Matrix3Xd normals = VertexNormals(*base, triangles);
  auto* objective = new DenoisingObjective(
      energy, free, anchor, *base, normals, weights, tau, result->median_edge,
      options.tangential_stiffness, triangles, reference_normals,
      options.orientation_weight, options.orientation_floor);
  std::vector<double> parameters(objective->NumParameters(), 0.0);
  ceres::GradientProblem problem(objective);  // takes ownership
  ceres::GradientProblemSolver::Options o;
  o.line_search_direction_type = ceres::LBFGS;
  o.max_lbfgs_rank = options.lbfgs_rank;
  o.use_approximate_eigenvalue_bfgs_scaling = options.lbfgs_eigenvalue_scaling;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = options.function_tolerance;
  o.gradient_tolerance = 1e-12;
  o.parameter_tolerance = 1e-14;
  o.logging_type = ceres::SILENT;
  o.update_state_every_iteration = true;
  DenoisingCallback callback(
      *objective, energy, parameters.data(), *base, rules,
      summary.trace.empty() ? 0 : summary.trace.back().iteration, start,
      &summary);
  o.callbacks.push_back(&callback);
  ceres::GradientProblemSolver::Summary s;
  ceres::Solve(o, problem, parameters.data(), &s);
  objective->Scatter(parameters.data(), base);
  summary.residual_evaluations += s.num_cost_evaluations;
  summary.jacobian_evaluations += s.num_gradient_evaluations;
  summary.evaluation_time +=
      s.cost_evaluation_time_in_seconds + s.gradient_evaluation_time_in_seconds;
  ++result->solves;
  if (summary.termination == Termination::kInterrupted ||
      summary.termination == Termination::kTimeLimit) {
    return false;
  }
  if (s.termination_type == ceres::FAILURE) {
    summary.termination = Termination::kFailure;
    summary.message = s.message;
    return false;
  }
  if (s.termination_type == ceres::NO_CONVERGENCE) ++result->capped_steps;
  return true;
}

// The root-mean-square distance between two states, vertices weighted.
double RmsDisplacement(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                       const Eigen::VectorXd& weights) {
  double sum = 0;
  for (int v = 0; v < a.cols(); ++v)
    sum += weights[v] * (a.col(v) - b.col(v)).squaredNorm();
  return std::sqrt(sum / std::max<Eigen::Index>(1, a.cols()));
}

// Scales `positions` about their centroid to the enclosed volume `target`
// (W is invariant under similarities, so this costs nothing in W); false,
// with nothing moved, where the volume is 0 or of the other sign.
bool RescaleToVolume(double target, const Eigen::Matrix3Xi& triangles,
                     Eigen::Matrix3Xd* positions) {
  const double volume = EnclosedVolume(*positions, triangles);
  if (volume == 0 || (volume > 0) != (target > 0)) return false;
  const Eigen::Vector3d centroid = positions->rowwise().mean();
  const double factor = std::cbrt(target / volume);
  *positions =
      ((positions->colwise() - centroid) * factor).colwise() + centroid;
  return true;
}

// Taubin's lambda/mu pairs of umbrella steps, each moving a vertex along its
// normal only: the noise along the normals smoothed away, the tangential
// layout, and with it the triangles' angles in the tangent plane, kept.
Eigen::Matrix3Xd SmoothedAlongNormals(const Eigen::Matrix3Xd& positions,
                                      const Eigen::Matrix3Xi& triangles,
                                      int rounds) {
  const int n = static_cast<int>(positions.cols());
  const std::vector<std::vector<int>> ring = VertexNeighbours(triangles, n);
  Eigen::Matrix3Xd x = positions;
  for (int round = 0; round < rounds; ++round) {
    for (const double factor : {0.5, -0.53}) {
      const Eigen::Matrix3Xd normals = VertexNormals(x, triangles);
      Eigen::Matrix3Xd next = x;
      for (int v = 0; v < n; ++v) {
        if (ring[v].empty() || !normals.col(v).allFinite()) continue;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int w : ring[v]) mean += x.col(w);
        mean /= static_cast<double>(ring[v].size());
        next.col(v) +=
            factor * normals.col(v) * normals.col(v).dot(mean - x.col(v));
      }
      x = next;
    }
  }
  return x;
}

}  // namespace

double EstimateNormalNoise(const Eigen::Matrix3Xd& positions,
                           const Eigen::Matrix3Xi& triangles,
                           const std::vector<char>& sampled) {
  // d_v = <n_v, x_v - (mean of the ring)>: the noise of v less the mean of
  // its ring's, plus the smooth surface's curvature term of order |H| h^2.
  // e = d - (ring mean of d) cancels that term to first order, where the
  // curvature varies slowly.  For independent normal offsets of standard
  // deviation sigma, e = B eps with B = (I - A)^2 (A the ring averaging),
  // so e_v / |B row v| has deviation sigma: its median absolute value over
  // 0.6745 is a robust estimate.
  const int n = static_cast<int>(positions.cols());
  const std::vector<std::vector<int>> ring = VertexNeighbours(triangles, n);
  const Eigen::Matrix3Xd normals = VertexNormals(positions, triangles);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    if (ring[v].empty()) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int w : ring[v]) mean += positions.col(w);
    mean /= static_cast<double>(ring[v].size());
    d[v] = normals.col(v).dot(positions.col(v) - mean);
  }
  std::vector<double> samples;
  samples.reserve(n);
  std::vector<std::pair<int, double>> row;  // B's row v, sparse
  for (int v = 0; v < n; ++v) {
    if (ring[v].empty() || (!sampled.empty() && !sampled[v])) continue;
    double e = d[v];
    for (int w : ring[v]) e -= d[w] / static_cast<double>(ring[v].size());
    // Row v of (I - A)^2 = I - 2A + A^2.
    row.clear();
    row.emplace_back(v, 1.0);
    const double kv = static_cast<double>(ring[v].size());
    for (int w : ring[v]) {
      row.emplace_back(w, -2 / kv);
      for (int u : ring[w])
        row.emplace_back(u, 1 / (kv * static_cast<double>(ring[w].size())));
    }
    std::sort(row.begin(), row.end());
    double squared = 0, entry = 0;
    for (size_t i = 0; i < row.size(); ++i) {
      entry += row[i].second;
      if (i + 1 == row.size() || row[i + 1].first != row[i].first) {
        squared += entry * entry;
        entry = 0;
      }
    }
    samples.push_back(std::abs(e) / std::sqrt(squared));
  }
  if (samples.empty()) return 0;
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2,
                   samples.end());
  return samples[samples.size() / 2] / 0.6744897501960817;
}

DenoiseSummary Denoise(const WillmoreEnergy& energy,
                       const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed,
                       const DenoiseOptions& options,
                       const StoppingRules& rules,
                       Eigen::Matrix3Xd* positions) {
  const auto start = std::chrono::steady_clock::now();
  DenoiseSummary result;
  SolveSummary& summary = result.solve;
  const Eigen::Matrix3Xd noisy = *positions;
  std::vector<int> free;
  for (int v = 0; v < noisy.cols(); ++v) {
    if (!fixed[v]) free.push_back(v);
  }
  const double h = MedianEdgeLength(noisy, triangles);
  result.median_edge = h;
  // One weight per vertex, as W counts one W_v per vertex: weighting the
  // data term by vertex area instead left small triangles to W, which
  // moved them farther (spot 0.083 h from the truth against 0.077 h,
  // camel-head 0.140 h against 0.120 h; tools/denoise_benchmark).
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(noisy.cols());
  summary.initial_W = energy.Evaluate(noisy);
  summary.termination = Termination::kConvergence;

  Eigen::Matrix3Xd base = noisy;
  // The faces' reference orientation (DenoiseOptions::orientation_weight):
  // the noisy input's vertex normals, each replaced by the mean over the
  // triangles at it of their corners' normals, reference_smoothing times.
  Eigen::Matrix3Xd reference_normals;
  if (options.orientation_weight > 0) {
    reference_normals = VertexNormals(noisy, triangles);
    for (int round = 0; round < options.reference_smoothing; ++round) {
      Eigen::Matrix3Xd next = Eigen::Matrix3Xd::Zero(3, noisy.cols());
      for (int t = 0; t < triangles.cols(); ++t) {
        const Eigen::Vector3d sum = reference_normals.col(triangles(0, t)) +
                                    reference_normals.col(triangles(1, t)) +
                                    reference_normals.col(triangles(2, t));
        for (int k = 0; k < 3; ++k) next.col(triangles(k, t)) += sum;
      }
      reference_normals = next.colwise().normalized();
    }
  }
  if (options.scale > 0) {
    // A fixed flow time tau = (scale h)^2 in `steps` equal steps.
    const double tau = std::pow(options.scale * h, 2);
    for (int k = 0; k < options.steps; ++k) {
      if (!BackwardEulerStep(energy, triangles, free, weights, options, rules,
                             tau / options.steps, options.flow ? base : noisy,
                             start, reference_normals, &base, &result)) {
        break;
      }
      result.tau += tau / options.steps;
    }
  } else {
    // The discrepancy principle: flow until the surface has moved as far
    // from the input as the noise that was estimated in it.
    // Estimated where the surface may move: a selection of a noisy patch
    // on a clean mesh has the patch's noise.
    std::vector<char> sampled;
    if (free.size() < static_cast<size_t>(noisy.cols())) {
      sampled.assign(noisy.cols(), 0);
      for (int v : free) sampled[v] = 1;
    }
    result.noise = options.noise > 0
                       ? options.noise * h
                       : EstimateNormalNoise(noisy, triangles, sampled);
    const double target = options.discrepancy * result.noise;
    double tau = std::pow(options.first_step * h, 2);
    double moved = 0;
    for (int k = 0; k < options.max_steps; ++k) {
      Eigen::Matrix3Xd next = base;
      if (!BackwardEulerStep(energy, triangles, free, weights, options, rules,
                             tau, base, start, reference_normals, &next,
                             &result)) {
        base = next;
        break;
      }
      const double next_moved = RmsDisplacement(next, noisy, weights);
      if (next_moved >= target) {
        // Stop on the target: the point of the last step's segment whose
        // distance to the input is the target (linear in between).
        const double alpha =
            next_moved > moved ? (target - moved) / (next_moved - moved) : 1;
        base += std::clamp(alpha, 0.0, 1.0) * (next - base);
        result.tau += std::clamp(alpha, 0.0, 1.0) * tau;
        break;
      }
      // At rest before the target (a surface near a Willmore critical
      // point, whose residual noise W no longer sees): a step that adds
      // less than 1% of the target ends the flow.
      const bool at_rest = next_moved - moved < 0.01 * target;
      base = next;
      moved = next_moved;
      result.tau += tau;
      if (at_rest) break;
      tau *= 2;
      if (k + 1 == options.max_steps) {
        summary.termination = Termination::kNoConvergence;
        summary.message =
            "the flow did not move the surface as far as the noise estimate "
            "in the steps allowed";
      }
    }
    result.moved = RmsDisplacement(base, noisy, weights);
  }
  *positions = base;

  if (result.capped_steps > 0 &&
      summary.termination == Termination::kConvergence) {
    summary.message = std::to_string(result.capped_steps) +
                      " of the steps reached their iteration limit";
  }
  // W sees circles, not lengths: where the flow thinned a triangle below
  // the floor of sound triangles, even the triangles out in the tangent
  // planes, which moves the surface only at second order in the edge
  // length (the torus at 0.3 h noise: 3.00 degrees against the input's
  // 13.02, then 13.8, and 0.071 h from the truth against 0.072).
  if (options.relaxation_steps > 0 &&
      SmallestTriangleAngle(*positions, triangles, fixed) <
          kSoundAngleFraction *
              SmallestTriangleAngle(noisy, triangles, fixed)) {
    RelaxTangentially(triangles, fixed, options.relaxation_steps,
                      /*step=*/0.5, positions);
    result.relaxed_tangentially = true;
  }
  const bool closed = energy.boundary() == BoundaryMode::kNone;
  if (closed) {
    result.volume_before = EnclosedVolume(noisy, triangles);
    const bool all_free = free.size() == static_cast<size_t>(noisy.cols());
    result.volume_after = EnclosedVolume(*positions, triangles);
    if (options.keep_volume && all_free) {
      result.volume_rescaled =
          RescaleToVolume(result.volume_before, triangles, positions);
      result.volume_after = EnclosedVolume(*positions, triangles);
    }
  }
  summary.final_W = energy.Evaluate(*positions);
  summary.total_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

DenoiseSummary DenoiseOverFreeRegion(const TriangleMesh& mesh,
                                     const WillmoreEnergy& energy,
                                     const EnergyOptions& energy_options,
                                     const std::vector<char>& fixed,
                                     const DenoiseOptions& options,
                                     const StoppingRules& rules,
                                     Eigen::Matrix3Xd* positions) {
  DenoiseSummary summary;
  const SolveSummary solve = SolveOverFreeRegion(
      mesh, energy, energy_options, fixed, rules,
      [&](const WillmoreEnergy& e, const Eigen::Matrix3Xi& triangles,
          const std::vector<char>& f, const StoppingRules& r,
          Eigen::Matrix3Xd* x) {
        // The input relaxed in its tangent planes first
        // (DenoiseOptions::input_relaxation_steps), so that the flips and
        // the flow see its triangles evened out; the volume stays the
        // input's.
        const bool relax_input = options.input_relaxation_steps > 0;
        const double input_volume =
            relax_input ? EnclosedVolume(*x, triangles) : 0;
        if (relax_input) {
          RelaxTangentially(triangles, f, options.input_relaxation_steps,
                            /*step=*/0.5, x);
        }
        // The flow's energy: on these triangles with the edges flipped that
        // are plainly not Delaunay on a copy smoothed along the normals
        // (the noise moves the angles; the copy's are the surface's).
        const WillmoreEnergy* flow = &e;
        MeshTopology flipped_topology;
        std::unique_ptr<WillmoreEnergy> flipped_energy;
        int flips = 0;
        if (options.flip_edges) {
          std::vector<char> movable(f.size());
          for (size_t v = 0; v < f.size(); ++v) movable[v] = !f[v];
          EdgeFlipOptions flip_options;
          flip_options.tolerance = options.flip_tolerance;
          EdgeFlipResult flip = FlipTowardDelaunay(
              SmoothedAlongNormals(*x, triangles, options.flip_smoothing),
              triangles, movable, flip_options);
          flips = flip.flips;
          if (flips > 0) {
            TriangleMesh flipped;
            flipped.positions = *x;
            flipped.triangles = std::move(flip.triangles);
            flipped_topology = BuildTopology(flipped);
            // `e` is the whole mesh's energy or a region's
            // (solve_region.h), and the flow's takes the same convention.
            flipped_energy = std::make_unique<WillmoreEnergy>(
                flipped_topology, &e == &energy
                                      ? energy_options
                                      : RegionEnergyOptions(energy_options));
            flow = flipped_energy.get();
          }
        }
        // The first and the last W are the mesh's own triangles' (over a
        // region, SolveOverFreeRegion adds the rest of the mesh to them and
        // to the trace, which is the flow's).
        const double initial_W = flips > 0 ? e.Evaluate(*x) : 0;
        summary = Denoise(*flow, triangles, f, options, r, x);
        summary.flipped_edges = flips;
        if (relax_input && summary.volume_rescaled) {
          summary.volume_before = input_volume;
          RescaleToVolume(input_volume, triangles, x);
          summary.volume_after = EnclosedVolume(*x, triangles);
        }
        if (flips > 0) {
          summary.solve.initial_W = initial_W;
          summary.solve.final_W = e.Evaluate(*x);
        }
        return summary.solve;
      },
      positions);
  summary.solve = solve;
  return summary;
}

}  // namespace willmore
