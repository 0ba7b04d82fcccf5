#include "willmore/tangential_relaxation.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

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
// A first solve that lowered W below this fraction of the input's has
// reached W's global minimum 0, thin triangles or not.
constexpr double kGlobalMinimumFraction = 1e-6;

// For each face corner, +1 or -1: the sign that orients the face
// consistently with the first face of its vertex's star, found by walking
// the star across its edges.  A manifold vertex's star is a disk, and
// orientable even where the mesh is not (a Klein bottle, a Moebius strip),
// so the signed sum of its faces' normals (VertexNormals with corner signs)
// is the star's normal up to a sign that the tangent-plane projection does
// not see.  On a consistently oriented mesh every sign is +1.
std::vector<std::array<double, 3>> StarOrientations(
    const Eigen::Matrix3Xi& triangles, int num_vertices) {
  const int num_faces = static_cast<int>(triangles.cols());
  std::vector<std::array<double, 3>> signs(num_faces, {1, 1, 1});
  std::vector<std::vector<std::pair<int, int>>> star(num_vertices);
  for (int f = 0; f < num_faces; ++f)
    for (int c = 0; c < 3; ++c) star[triangles(c, f)].emplace_back(f, c);
  // +1 where face f runs from its corner c to w, -1 where from w to c, 0
  // where w is not in f.
  auto direction = [&](int f, int c, int w) {
    if (triangles((c + 1) % 3, f) == w) return 1;
    if (triangles((c + 2) % 3, f) == w) return -1;
    return 0;
  };
  std::vector<double> sign;
  std::vector<int> queue;
  for (int v = 0; v < num_vertices; ++v) {
    const std::vector<std::pair<int, int>>& corners = star[v];
    const int k = static_cast<int>(corners.size());
    sign.assign(k, 0);
    for (int start = 0; start < k; ++start) {
      if (sign[start] != 0) continue;
      sign[start] = 1;
      queue.assign(1, start);
      while (!queue.empty()) {
        const int a = queue.back();
        queue.pop_back();
        const auto [fa, ca] = corners[a];
        for (int b = 0; b < k; ++b) {
          if (sign[b] != 0) continue;
          const auto [fb, cb] = corners[b];
          for (const int w :
               {triangles((ca + 1) % 3, fa), triangles((ca + 2) % 3, fa)}) {
            const int db = direction(fb, cb, w);
            if (db == 0) continue;
            // Faces oriented alike run their shared edge in opposite
            // directions.
            sign[b] = -sign[a] * direction(fa, ca, w) * db;
            queue.push_back(b);
            break;
          }
        }
      }
    }
    for (int a = 0; a < k; ++a)
      signs[corners[a].first][corners[a].second] = sign[a];
  }
  return signs;
}

}  // namespace

void RelaxTangentially(const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed, int iterations,
                       double step, Eigen::Matrix3Xd* positions) {
  const int n = static_cast<int>(positions->cols());
  const std::vector<std::vector<int>> neighbours =
      VertexNeighbours(triangles, n);
  const std::vector<std::array<double, 3>> signs =
      StarOrientations(triangles, n);
  Eigen::Matrix3Xd next = *positions;
  for (int round = 0; round < iterations; ++round) {
    const Eigen::Matrix3Xd normals =
        VertexNormals(*positions, triangles, signs);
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

SolveSummary MinimizeRelaxingOnCollapse(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules, int rounds,
    Eigen::Matrix3Xd* positions, bool redo_where_thinned) {
  SolveSummary total;
  const Eigen::Matrix3Xd input = *positions;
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
  // The iterations the rounds share: those left after the first solve, or
  // a fresh max_iterations where it is redone from the input.
  int iterations_before_rounds = 0;
  bool rounds_ran = false;
  // Set where the first solve is redone (below).
  std::string redo_note;
  auto smallest_angle = [&](const Eigen::Matrix3Xd& x) {
    return SmallestTriangleAngle(x, mesh.triangles, fixed);
  };
  auto sound = [&](const Eigen::Matrix3Xd& x) {
    return smallest_angle(x) >= angle_floor;
  };
  for (int round = 0;; ++round) {
    StoppingRules next = NextStageRules(rules, total);
    if (round > 0) {
      next.min_angle = angle_floor;
      // The rounds share the iterations (each round's first record, its
      // relaxed start, is numbered on too).
      next.max_iterations =
          rules.max_iterations -
          (total.trace.back().iteration + 1 - iterations_before_rounds);
    }
    // MinimizeOverFreeRegion reads the mesh's triangles, the solve's
    // positions from `positions`.
    const SolveSummary solve = MinimizeOverFreeRegion(
        mesh, energy, energy_options, fixed, options, next, positions);
    AppendStage(solve, &total);
    if (round > 0) {
      rounds_ran = true;
      const double W = solve.final_W;  // the whole mesh's
      if (W < best_W - progress * (total.initial_W - W)) {
        rounds_without_progress = 0;
      } else {
        ++rounds_without_progress;
      }
      // A round that began below the floor (a relaxation that could not
      // lift a thin triangle) ends where it began, and does not count.
      if (W < best_W && sound(*positions)) {
        best_W = W;
        best = *positions;
      }
    }
    // W thins triangles without shortening an edge to the guard too (the
    // figure-8 Klein bottle of configs/klein-bottle.flags: after 300
    // iterations a smallest angle of 1.03 degrees against 17.6 in the
    // input, its rings bunched to a sixtieth of the median edge, an edge
    // collapsing at iteration 756).  Unless W has fallen to its global
    // minimum 0 (a round sphere or a plane: their triangles may be as thin
    // as reaching it takes, as the free cathead's flat polygon, W 2.3e-9
    // at 0.76 degrees), the solve is redone from the input in the rounds,
    // each ended at the floor, with max_iterations of their own.
    const bool stopped = solve.termination == Termination::kInterrupted ||
                         solve.termination == Termination::kTimeLimit ||
                         solve.termination == Termination::kFailure;
    const bool may_redo =
        round == 0 && redo_where_thinned && rounds > 0 && !stopped &&
        solve.termination != Termination::kEdgeCollapse &&
        solve.final_W > kGlobalMinimumFraction * total.initial_W;
    const double thinned = may_redo ? smallest_angle(*positions) : 0;
    if (may_redo && thinned < angle_floor) {
      char note[200];
      std::snprintf(note, sizeof(note),
                    "the first solve left a triangle at %.3g degrees (W "
                    "%.6g) without an edge collapsing; redone from the input "
                    "in rounds ended at %.3g degrees",
                    thinned * 180 / M_PI, solve.final_W,
                    angle_floor * 180 / M_PI);
      redo_note = note;
      iterations_before_rounds = total.trace.back().iteration + 1;
      *positions = input;
      continue;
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
  // Once the rounds have begun, the result is a state above the floor: the
  // lowest W among them (the input included).
  if (best_W < total.final_W || (rounds_ran && !sound(*positions))) {
    *positions = best;
    total.final_W = energy.Evaluate(best);
    total.restored_best_iterate = true;
    total.message +=
        "; the result is the lowest W reached with every triangle at a free "
        "vertex above half the input's smallest angle";
  }
  if (!redo_note.empty()) total.message = redo_note + "; " + total.message;
  return total;
}

}  // namespace willmore
