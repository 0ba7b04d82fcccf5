#include "willmore/tangential_relaxation.h"

#include <limits>
#include <string>

#include "willmore/mesh_measures.h"
#include "willmore/solve_region.h"
#include "willmore/topology.h"

namespace willmore {

namespace {

// The rounds end when this many in a row lowered W by less than this
// fraction of its decrease so far (or the rules' progress_tolerance, where
// they have a progress rule: a fill's 1e-2).
constexpr double kRelaxationProgress = 1e-3;
constexpr int kRelaxationPatience = 3;

}  // namespace

void RelaxTangentially(const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed, int iterations,
                       double step, Eigen::Matrix3Xd* positions) {
  const int n = static_cast<int>(positions->cols());
  const std::vector<std::vector<int>> neighbours =
      VertexNeighbours(triangles, n);
  Eigen::Matrix3Xd next = *positions;
  for (int round = 0; round < iterations; ++round) {
    const Eigen::Matrix3Xd normals = VertexNormals(*positions, triangles);
    for (int v = 0; v < n; ++v) {
      if (fixed[v] || neighbours[v].empty()) continue;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int w : neighbours[v]) centroid += positions->col(w);
      centroid /= static_cast<double>(neighbours[v].size());
      Eigen::Vector3d offset = centroid - positions->col(v);
      const Eigen::Vector3d normal = normals.col(v);
      offset -= offset.dot(normal) * normal;
      next.col(v) = positions->col(v) + step * offset;
    }
    *positions = next;
  }
}

SolveSummary MinimizeRelaxingOnCollapse(const TriangleMesh& mesh,
                                        const WillmoreEnergy& energy,
                                        const EnergyOptions& energy_options,
                                        const std::vector<char>& fixed,
                                        const SolverOptions& options,
                                        const StoppingRules& rules, int rounds,
                                        Eigen::Matrix3Xd* positions) {
  SolveSummary total;
  total.initial_W = energy.Evaluate(*positions);
  // After the first collapse, each round ends where a triangle at a free
  // vertex would fall below this (radians).
  const double angle_floor =
      kSoundAngleFraction *
      SmallestTriangleAngle(*positions, mesh.triangles, fixed);
  // The lowest W a round after the first collapse reached (its triangles
  // above the floor; the input is such a state too), and the rounds since W
  // last fell by more than kRelaxationProgress of its decrease so far.
  double best_W = total.initial_W;
  Eigen::Matrix3Xd best = *positions;
  int rounds_without_progress = 0;
  const double progress = rules.progress_window > 0 ? rules.progress_tolerance
                                                    : kRelaxationProgress;
  for (int round = 0;; ++round) {
    StoppingRules next = NextStageRules(rules, total);
    if (round > 0) {
      next.min_angle = angle_floor;
      // The rounds share the iterations (each round's first record, its
      // relaxed start, is numbered on too).
      next.max_iterations =
          rules.max_iterations - total.trace.back().iteration - 1;
    }
    // MinimizeOverFreeRegion reads the mesh's triangles, the solve's
    // positions from `positions`.
    const SolveSummary solve = MinimizeOverFreeRegion(
        mesh, energy, energy_options, fixed, options, next, positions);
    AppendStage(solve, &total);
    if (round > 0) {
      const double W = solve.final_W;  // the whole mesh's
      if (W < best_W - progress * (total.initial_W - W)) {
        rounds_without_progress = 0;
      } else {
        ++rounds_without_progress;
      }
      if (W < best_W) {
        best_W = W;
        best = *positions;
      }
    }
    if (solve.termination != Termination::kEdgeCollapse || round == rounds ||
        (round > 0 &&
         next.max_iterations <= static_cast<int>(solve.trace.size()) - 1)) {
      break;
    }
    if (rounds_without_progress == kRelaxationPatience) {
      total.termination = Termination::kConvergence;
      total.message =
          "W fell by less than " + std::to_string(progress) +
          " of its decrease in " + std::to_string(kRelaxationPatience) +
          " rounds of relaxation, each ended where a triangle at a free "
          "vertex would have fallen below half the input's smallest angle";
      break;
    }
    RelaxTangentially(mesh.triangles, fixed, /*iterations=*/5, /*step=*/0.5,
                      positions);
  }
  total.final_W = energy.Evaluate(*positions);
  if (best_W < total.final_W) {
    *positions = best;
    total.final_W = energy.Evaluate(best);
    total.restored_best_iterate = true;
    total.message +=
        "; the result is the lowest W reached with every triangle at a free "
        "vertex above half the input's smallest angle";
  }
  return total;
}

}  // namespace willmore
