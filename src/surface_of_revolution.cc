#include "willmore/surface_of_revolution.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "willmore/surface_constraints.h"

namespace willmore {
namespace {

// Groups the items of `order` (already sorted by key) into runs whose
// consecutive keys differ by at most `tolerance`.
template <typename Key>
std::vector<std::vector<int>> Runs(const std::vector<int>& order, Key key,
                                   double tolerance) {
  std::vector<std::vector<int>> runs;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || key(order[i]) - key(order[i - 1]) > tolerance)
      runs.emplace_back();
    runs.back().push_back(order[i]);
  }
  return runs;
}

}  // namespace

bool FindRevolutionRings(const TriangleMesh& mesh, double tolerance,
                         RevolutionRings* rings, std::string* why) {
  const Eigen::Matrix3Xd& x = mesh.positions;
  const int n = mesh.num_vertices();
  const double diagonal =
      (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
  const double tol = tolerance * diagonal;
  rings->axis = x.topRows<2>().rowwise().mean();
  std::vector<double> rho(n), height(n);
  rings->angle.resize(n);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector2d d = x.col(v).head<2>() - rings->axis;
    rho[v] = d.norm();
    height[v] = x(2, v);
    rings->angle[v] = std::atan2(d.y(), d.x());
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return height[a] < height[b]; });
  rings->ring_of_vertex.assign(n, -1);
  std::vector<Eigen::Vector2d> profile;
  for (std::vector<int> level : Runs(
           order, [&](int v) { return height[v]; }, tol)) {
    std::sort(level.begin(), level.end(),
              [&](int a, int b) { return rho[a] < rho[b]; });
    for (const std::vector<int>& ring : Runs(
             level, [&](int v) { return rho[v]; }, tol)) {
      double mean_rho = 0, mean_height = 0;
      for (int v : ring) {
        rings->ring_of_vertex[v] = static_cast<int>(profile.size());
        mean_rho += rho[v];
        mean_height += height[v];
      }
      const double count = static_cast<double>(ring.size());
      profile.emplace_back(mean_rho / count, mean_height / count);
    }
  }
  const int num_rings = static_cast<int>(profile.size());
  rings->profile.resize(2, num_rings);
  for (int r = 0; r < num_rings; ++r) rings->profile.col(r) = profile[r];
  if (num_rings == n) {
    *why = "no two vertices share a height and a distance from the axis";
    return false;
  }
  rings->neighbours.assign(num_rings, {-1, -1});
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int a = rings->ring_of_vertex[mesh.triangles(c, t)];
      const int b = rings->ring_of_vertex[mesh.triangles((c + 1) % 3, t)];
      if (a == b) continue;
      for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
        std::array<int, 2>& next = rings->neighbours[from];
        if (next[0] == to || next[1] == to) continue;
        if (next[0] >= 0 && next[1] >= 0) {
          *why = "the ring at distance " + std::to_string(profile[from].x()) +
                 ", height " + std::to_string(profile[from].y()) +
                 " meets more than two others (not a grid of revolution)";
          return false;
        }
        next[next[0] < 0 ? 0 : 1] = to;
      }
    }
  }
  for (int r = 0; r < num_rings; ++r) {
    const bool on_axis = profile[r].x() <= tol;
    if (!on_axis && rings->neighbours[r][1] < 0) {
      *why = "the ring at distance " + std::to_string(profile[r].x()) +
             ", height " + std::to_string(profile[r].y()) +
             " ends the profile off the axis (the mesh is open)";
      return false;
    }
  }
  return true;
}

void PlaceRings(const RevolutionRings& rings, const Eigen::Matrix2Xd& profile,
                Eigen::Matrix3Xd* positions) {
  for (int v = 0; v < static_cast<int>(rings.ring_of_vertex.size()); ++v) {
    const Eigen::Vector2d p = profile.col(rings.ring_of_vertex[v]);
    positions->col(v) << rings.axis.x() + p.x() * std::cos(rings.angle[v]),
        rings.axis.y() + p.x() * std::sin(rings.angle[v]), p.y();
  }
}

namespace {

// Vertex v's gradient along its ring's distance from the axis: the chain
// rule through x_v = axis + (rho cos phi_v, rho sin phi_v, z).
double AlongDistance(const RevolutionRings& rings,
                     const Eigen::Matrix3Xd& gradient, int v) {
  return gradient(0, v) * std::cos(rings.angle[v]) +
         gradient(1, v) * std::sin(rings.angle[v]);
}

// A gradient over the vertices taken to each ring's distance and height.
Eigen::VectorXd AlongProfile(const RevolutionRings& rings,
                             const Eigen::Matrix3Xd& gradient) {
  Eigen::VectorXd reduced = Eigen::VectorXd::Zero(2 * rings.num_rings());
  for (int v = 0; v < static_cast<int>(rings.ring_of_vertex.size()); ++v) {
    const int r = rings.ring_of_vertex[v];
    reduced[2 * r] += AlongDistance(rings, gradient, v);
    reduced[2 * r + 1] += gradient(2, v);
  }
  return reduced;
}

// A gradient over the vertices taken to the rings' normal motions (the
// chain rule of ProfileObjective).
Eigen::VectorXd AlongProfileNormals(const RevolutionRings& rings,
                                    const Eigen::Matrix2Xd& normals,
                                    const Eigen::Matrix3Xd& gradient) {
  Eigen::VectorXd reduced = Eigen::VectorXd::Zero(rings.num_rings());
  for (int v = 0; v < static_cast<int>(rings.ring_of_vertex.size()); ++v) {
    const int r = rings.ring_of_vertex[v];
    reduced[r] += AlongDistance(rings, gradient, v) * normals(0, r) +
                  gradient(2, v) * normals(1, r);
  }
  return reduced;
}

// W of the rings moved along their normals n_r in the meridian half-plane:
// profile_r = base_r + s_r n_r, one parameter a ring.  With a reduced volume
// v0 to hold (area and volume held: W and v are both scale-invariant), the
// augmented Lagrangian W + lambda (v - v0) + (k / 2) (v - v0)^2 instead.
class ProfileObjective : public ceres::FirstOrderFunction {
 public:
  struct ReducedVolumeTerm {
    const Eigen::Matrix3Xi* triangles = nullptr;  // null: none
    double target = 0, multiplier = 0, weight = 0;
  };

  ProfileObjective(const WillmoreEnergy& energy, const RevolutionRings& rings,
                   Eigen::Matrix2Xd base, Eigen::Matrix2Xd normals,
                   const ReducedVolumeTerm& term, Eigen::Matrix3Xd* scratch)
      : energy_(energy),
        rings_(rings),
        base_(std::move(base)),
        normals_(std::move(normals)),
        term_(term),
        scratch_(*scratch),
        gradient_(3, scratch->cols()) {}

  int NumParameters() const override { return rings_.num_rings(); }

  Eigen::Matrix2Xd Profile(const double* s) const {
    Eigen::Matrix2Xd profile = base_;
    for (int r = 0; r < rings_.num_rings(); ++r)
      profile.col(r) += s[r] * normals_.col(r);
    return profile;
  }

  bool Evaluate(const double* s, double* cost,
                double* gradient) const override {
    PlaceRings(rings_, Profile(s), &scratch_);
    *cost = energy_.Evaluate(scratch_, gradient ? &gradient_ : nullptr);
    if (term_.triangles != nullptr) {
      // v = 6 sqrt(pi) V / A^(3/2): grad v = v (grad V / V - 3/2 grad A / A).
      const double area =
          AreaAndGradient(scratch_, *term_.triangles, &area_gradient_);
      const double volume =
          VolumeAndGradient(scratch_, *term_.triangles, &volume_gradient_);
      const double v = ReducedVolume(area, volume);
      const double gap = v - term_.target;
      *cost += term_.multiplier * gap + 0.5 * term_.weight * gap * gap;
      if (gradient) {
        gradient_ += (term_.multiplier + term_.weight * gap) * v *
                     (volume_gradient_ / volume - 1.5 * area_gradient_ / area);
      }
    }
    if (gradient != nullptr) {
      Eigen::Map<Eigen::VectorXd>(gradient, NumParameters()) =
          AlongProfileNormals(rings_, normals_, gradient_);
    }
    return std::isfinite(*cost);
  }

 private:
  const WillmoreEnergy& energy_;
  const RevolutionRings& rings_;
  const Eigen::Matrix2Xd base_, normals_;
  const ReducedVolumeTerm term_;
  Eigen::Matrix3Xd& scratch_;
  mutable Eigen::Matrix3Xd gradient_, area_gradient_, volume_gradient_;
};

// The profile of a mesh of revolution (each ring's mean distance from the
// axis and height), robust to rings drifted apart by roundoff.
Eigen::Matrix2Xd MeanProfile(const RevolutionRings& rings,
                             const Eigen::Matrix3Xd& x) {
  Eigen::Matrix2Xd profile = Eigen::Matrix2Xd::Zero(2, rings.num_rings());
  Eigen::VectorXd count = Eigen::VectorXd::Zero(rings.num_rings());
  for (int v = 0; v < static_cast<int>(rings.ring_of_vertex.size()); ++v) {
    const int r = rings.ring_of_vertex[v];
    profile(0, r) += (x.col(v).head<2>() - rings.axis).norm();
    profile(1, r) += x(2, v);
    ++count[r];
  }
  for (int r = 0; r < rings.num_rings(); ++r) profile.col(r) /= count[r];
  return profile;
}

// Each ring's unit normal to the profile: across the chord of its two
// neighbours, or along the axis for a ring on it.
Eigen::Matrix2Xd ProfileNormals(const RevolutionRings& rings,
                                const Eigen::Matrix2Xd& profile) {
  Eigen::Matrix2Xd normals(2, rings.num_rings());
  for (int r = 0; r < rings.num_rings(); ++r) {
    const auto& [a, b] = rings.neighbours[r];
    if (b < 0) {
      normals.col(r) << 0, 1;
      continue;
    }
    const Eigen::Vector2d chord = profile.col(b) - profile.col(a);
    normals.col(r) = Eigen::Vector2d(chord.y(), -chord.x()).normalized();
  }
  return normals;
}

// Onto the targets by Gauss-Newton over the rings' distances and heights
// (the shortest such move to first order), halving a step until the
// violation falls, to 1e-13 relative.  Not ConstraintProjector::Project,
// which moves every vertex on its own: on a grid whose diagonals all turn
// one way the gradient of the area has a part around the axis, and putting
// the rings back on their angles afterwards undid 8e-8 of the volume.
void ProjectProfile(const Eigen::Matrix3Xi& triangles,
                    const RevolutionRings& rings,
                    const SurfaceConstraints& targets,
                    Eigen::Matrix3Xd* positions) {
  Eigen::Matrix2Xd profile = MeanProfile(rings, *positions);
  PlaceRings(rings, profile, positions);
  Eigen::Matrix3Xd area_gradient, volume_gradient;
  auto linearize = [&](const Eigen::Matrix3Xd& x, Eigen::VectorXd* residual,
                       Eigen::MatrixXd* jacobian) {
    const double area = AreaAndGradient(x, triangles, &area_gradient);
    const double volume = VolumeAndGradient(x, triangles, &volume_gradient);
    std::vector<std::pair<double, Eigen::VectorXd>> rows;
    if (targets.area) {
      rows.push_back({area / *targets.area - 1,
                      AlongProfile(rings, area_gradient) / *targets.area});
    }
    if (targets.volume) {
      rows.push_back({volume / *targets.volume - 1,
                      AlongProfile(rings, volume_gradient) / *targets.volume});
    }
    residual->resize(static_cast<int>(rows.size()));
    jacobian->resize(static_cast<int>(rows.size()), 2 * rings.num_rings());
    for (size_t k = 0; k < rows.size(); ++k) {
      (*residual)[static_cast<int>(k)] = rows[k].first;
      jacobian->row(static_cast<int>(k)) = rows[k].second.transpose();
    }
  };
  Eigen::VectorXd residual;
  Eigen::MatrixXd jacobian;
  linearize(*positions, &residual, &jacobian);
  Eigen::Matrix3Xd trial = *positions;
  for (int step = 0; step < 50; ++step) {
    const double violation = residual.lpNorm<Eigen::Infinity>();
    if (violation <= 1e-13) return;
    const Eigen::MatrixXd gram = jacobian * jacobian.transpose();
    const Eigen::VectorXd move =
        -jacobian.transpose() * gram.ldlt().solve(residual);
    bool improved = false;
    for (double t = 1; t > 1e-4 && !improved; t /= 2) {
      Eigen::Matrix2Xd next = profile;
      for (int r = 0; r < rings.num_rings(); ++r)
        next.col(r) += t * move.segment<2>(2 * r);
      PlaceRings(rings, next, &trial);
      Eigen::VectorXd trial_residual;
      Eigen::MatrixXd trial_jacobian;
      linearize(trial, &trial_residual, &trial_jacobian);
      if (trial_residual.allFinite() &&
          trial_residual.lpNorm<Eigen::Infinity>() < violation) {
        profile = next;
        *positions = trial;
        residual = trial_residual;
        jacobian = trial_jacobian;
        improved = true;
      }
    }
    if (!improved) return;
  }
}

class RecordingCallback : public ceres::IterationCallback {
 public:
  RecordingCallback(const ProfileObjective& objective, const double* s,
                    const RevolutionRings& rings, ProgressTracker* tracker,
                    int first_iteration, Eigen::Matrix3Xd* positions)
      : objective_(objective),
        s_(s),
        rings_(rings),
        tracker_(*tracker),
        first_iteration_(first_iteration),
        positions_(*positions) {}

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    if (summary.iteration == 0) return ceres::SOLVER_CONTINUE;
    PlaceRings(rings_, objective_.Profile(s_), &positions_);
    return tracker_.Record(first_iteration_ + summary.iteration, positions_,
                           summary.step_size, summary.step_is_successful)
               ? ceres::SOLVER_CONTINUE
               : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

 private:
  const ProfileObjective& objective_;
  const double* s_;
  const RevolutionRings& rings_;
  ProgressTracker& tracker_;
  const int first_iteration_;
  Eigen::Matrix3Xd& positions_;
};

}  // namespace

SolveSummary MinimizeAmongSurfacesOfRevolution(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xi& triangles,
    const RevolutionRings& rings, const SurfaceConstraints& targets,
    const RevolutionOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions) {
  SolveSummary summary;
  const std::vector<char> fixed(positions->cols(), 0);
  ProgressTracker tracker(energy, fixed, rules, &summary);
  tracker.Record(0, *positions, 0, true);
  Eigen::Matrix2Xd profile = rings.profile;
  Eigen::Matrix3Xd scratch = *positions;
  // Area and volume held: the reduced volume, by the augmented Lagrangian
  // (its multiplier updated after each round), then the exact projection.
  ProfileObjective::ReducedVolumeTerm term;
  if (targets.area && targets.volume) {
    term.triangles = &triangles;
    term.target = ReducedVolume(*targets.area, *targets.volume);
    term.weight = options.reduced_volume_weight;
  }
  auto reduced_volume_gap = [&](const Eigen::Matrix3Xd& x) {
    return ReducedVolume(AreaAndGradient(x, triangles, &scratch),
                         VolumeAndGradient(x, triangles, &scratch)) -
           term.target;
  };
  int iteration = 0;
  double W = summary.initial_W;
  summary.termination = Termination::kNoConvergence;
  while (iteration < rules.max_iterations) {
    const int budget = std::min(options.iterations_per_round,
                                rules.max_iterations - iteration);
    auto* objective = new ProfileObjective(
        energy, rings, profile, ProfileNormals(rings, profile), term, &scratch);
    ceres::GradientProblem problem(objective);  // takes ownership
    std::vector<double> s(rings.num_rings(), 0.0);
    ceres::GradientProblemSolver::Options o;
    o.line_search_direction_type = ceres::LBFGS;
    o.max_num_iterations = budget;
    o.function_tolerance = 1e-15;
    o.gradient_tolerance = 1e-14;
    o.parameter_tolerance = 1e-16;
    o.logging_type = ceres::SILENT;
    o.update_state_every_iteration = true;
    RecordingCallback callback(*objective, s.data(), rings, &tracker, iteration,
                               positions);
    o.callbacks.push_back(&callback);
    ceres::GradientProblemSolver::Summary round;
    ceres::Solve(o, problem, s.data(), &round);
    summary.residual_evaluations += round.num_cost_evaluations;
    summary.jacobian_evaluations += round.num_gradient_evaluations;
    summary.evaluation_time += round.cost_evaluation_time_in_seconds +
                               round.gradient_evaluation_time_in_seconds;
    profile = objective->Profile(s.data());
    PlaceRings(rings, profile, positions);
    const int done = static_cast<int>(round.iterations.size()) - 1;
    iteration += std::max(done, 1);
    if (summary.termination != Termination::kNoConvergence) break;  // a rule
    const double next_W = energy.Evaluate(*positions);
    double gap = 0;
    if (term.triangles != nullptr) {
      gap = reduced_volume_gap(*positions);
      term.multiplier += term.weight * gap;
    }
    const bool settled =
        !(next_W < W - options.function_tolerance * std::abs(W));
    W = next_W;
    if (settled && std::abs(gap) <= options.reduced_volume_tolerance) {
      summary.termination = Termination::kConvergence;
      summary.message =
          "a round along the profile's normals lowered W by less than the "
          "function tolerance";
      break;
    }
  }
  if (summary.termination == Termination::kNoConvergence)
    summary.message = "the iteration limit was reached";
  tracker.Finish(positions);
  if (!targets.empty()) {
    // W and the reduced volume are scale-invariant, so the rounds left the
    // scale free: scaling about the centroid to the held area (or else the
    // held volume) first leaves the projection only the reduced volume's
    // small gap to close.
    const double factor =
        targets.area
            ? std::sqrt(*targets.area /
                        AreaAndGradient(*positions, triangles, &scratch))
            : std::cbrt(*targets.volume /
                        VolumeAndGradient(*positions, triangles, &scratch));
    const Eigen::Vector3d centroid = positions->rowwise().mean();
    *positions =
        ((positions->colwise() - centroid) * factor).colwise() + centroid;
    const ConstraintProjector projector(triangles, fixed, targets);
    ProjectProfile(triangles, rings, targets, positions);
    Eigen::Matrix3Xd gradient;
    summary.final_W = energy.Evaluate(*positions, &gradient);
    summary.constraints = projector.Report(*positions, gradient);
    // The multipliers of grad W = p grad V - sigma grad A over the motions
    // the rounds make, the profile's normal ones: over every vertex motion
    // the fit would be dominated by the sliding along the profile, which
    // the rounds leave alone (the discrete energy's, not the model's).
    const Eigen::Matrix2Xd normals =
        ProfileNormals(rings, MeanProfile(rings, *positions));
    Eigen::Matrix3Xd area_gradient, volume_gradient;
    AreaAndGradient(*positions, triangles, &area_gradient);
    VolumeAndGradient(*positions, triangles, &volume_gradient);
    const Eigen::VectorXd g = AlongProfileNormals(rings, normals, gradient);
    // Columns: the area's gradient, then the volume's, the held ones.
    std::vector<const Eigen::Matrix3Xd*> held;
    if (targets.area) held.push_back(&area_gradient);
    if (targets.volume) held.push_back(&volume_gradient);
    Eigen::MatrixXd basis(g.size(), static_cast<int>(held.size()));
    for (size_t k = 0; k < held.size(); ++k) {
      basis.col(static_cast<int>(k)) =
          AlongProfileNormals(rings, normals, *held[k]);
    }
    const Eigen::VectorXd fit = basis.colPivHouseholderQr().solve(g);
    ConstraintMultipliers& m = summary.constraints->multipliers;
    m.tension = targets.area ? -fit[0] : 0;
    m.pressure = targets.volume ? fit[static_cast<int>(held.size()) - 1] : 0;
    m.stationarity = g.norm() > 0 ? (g - basis * fit).norm() / g.norm() : 0;
  }
  return summary;
}

}  // namespace willmore
