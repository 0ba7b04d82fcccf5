#include "willmore/restoration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "known_patches.h"
#include "willmore/classical_smoothing.h"
#include "willmore/denoise.h"
#include "willmore/errors.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_measures.h"
#include "willmore/solve_region.h"
#include "willmore/tangential_relaxation.h"
#include "willmore/vertex_constraints.h"

namespace willmore {

bool ValidateRestorationOptions(const RestorationOptions& options,
                                std::string* why) {
  if (!(options.scale >= 0)) {
    *why =
        "the restoration scale must be >= 0 (0: the bi-Laplacian fair "
        "alone; inf: the Willmore patch)";
  } else if (options.rounds <= 0) {
    *why = "the number of restoration rounds must be > 0";
  } else if (options.max_iterations <= 0) {
    *why = "the iteration limit of a restoration round must be > 0";
  } else if (!(options.function_tolerance > 0)) {
    *why = "the function tolerance must be > 0";
  } else if (options.validation_patches <= 0) {
    *why = "the number of validation patches must be > 0";
  } else if (std::any_of(options.candidates.begin(), options.candidates.end(),
                         [](const RestorationCandidate& c) {
                           return !(c.scale >= 0);
                         })) {
    *why = "a restoration candidate's scale must be >= 0";
  } else if (options.relaxation_steps < 0) {
    *why = "the number of relaxation steps must be >= 0";
  } else {
    return true;
  }
  return false;
}

void CheckRestorationSelection(const Eigen::Matrix3Xi& triangles,
                               const std::vector<char>& fixed) {
  const int unheld = FreeVerticesWithoutHeldSurroundings(triangles, fixed);
  if (unheld > 0) {
    throw OptionsError(
        "the selection frees " + std::to_string(unheld) +
        " vertices with no held vertex around their part of the mesh; a "
        "restoration rebuilds a region from the surface around it (for a "
        "whole closed part, use minimize, or denoise with the same "
        "selection)");
  }
}

namespace {

// The restoration of the free vertices of one mesh (a solve region): the
// bi-Laplacian fair, then the flow along the normals for (scale h)^2.
SolveSummary RestoreFreeVertices(const WillmoreEnergy& energy,
                                 const Eigen::Matrix3Xi& triangles,
                                 const std::vector<char>& fixed,
                                 const RestorationOptions& options,
                                 const StoppingRules& rules,
                                 Eigen::Matrix3Xd* positions) {
  if (options.bilaplacian_start)
    BiLaplacianFair(triangles, fixed, options.start_weights, positions);
  if (options.scale == 0) {
    // The fair alone: a trace of its one state.
    SolveSummary summary;
    Eigen::Matrix3Xd gradient;
    IterationRecord record;
    record.W = energy.Evaluate(*positions, &gradient);
    for (int v = 0; v < gradient.cols(); ++v)
      if (fixed[v]) gradient.col(v).setZero();
    record.gradient_norm = gradient.norm();
    summary.trace.push_back(record);
    summary.initial_W = summary.final_W = record.W;
    summary.termination = Termination::kConvergence;
    summary.message = "the bi-Laplacian fair alone (restoration scale 0)";
    if (rules.on_progress) rules.on_progress(ProgressUpdate{record, 0});
    return summary;
  }
  // Backward-Euler steps along the normals; of infinite time, the
  // minimisation of W along them.
  DenoiseOptions along;
  along.scale = options.scale;
  along.steps = options.rounds;
  along.flow = true;
  along.tangential_stiffness = std::numeric_limits<double>::infinity();
  along.keep_volume = false;
  // The fair start has no turned faces to keep from turning
  // (the benchmark's figures are without the orientation term).
  along.orientation_weight = 0;
  along.max_iterations = options.max_iterations;
  along.lbfgs_eigenvalue_scaling = false;  // denoise.h
  // The rank the restoration's choice was measured with
  // (tools/restoration_benchmark); the denoiser's default is smaller.
  along.lbfgs_rank = 20;
  along.relaxation_steps = 0;  // the vertices stay on their normal lines
  along.function_tolerance = options.function_tolerance;
  return Denoise(energy, triangles, fixed, along, rules, positions).solve;
}

}  // namespace

std::string Describe(const RestorationCandidate& candidate) {
  const std::string start = ToString(candidate.start_weights);
  if (candidate.scale == 0) return "the " + start + " fair alone";
  if (std::isinf(candidate.scale))
    return "the Willmore patch (from the " + start + " fair)";
  std::ostringstream text;
  text << "the flow for (" << candidate.scale << " h)^2 from the " << start
       << " fair";
  return text.str();
}

std::string DescribePatchErrors(const RestorationChoice& choice) {
  std::ostringstream text;
  text.precision(3);
  for (const RestorationCandidate& candidate : choice.candidates) {
    text << (&candidate == &choice.candidates.front() ? "" : ", ")
         << Describe(candidate) << " " << candidate.patch_error;
  }
  return text.str();
}

std::vector<RestorationCandidate> RestorationCandidates() {
  const double inf = std::numeric_limits<double>::infinity();
  // The Willmore patch first: on an exact tie it is kept.  The cotan
  // fair's weights come from the damaged positions, which the known
  // patches do not have; the uniform fair's come from the connectivity
  // alone, so the flow from it is judged on them as it will fare in the
  // region (restoration_benchmark --cases=patches --patch_radius=0.05: the
  // elephant's three cases 0.298 / 0.242 / 0.219 h -> 0.145).
  return {{LaplacianWeights::kCotangent, inf, 0},
          {LaplacianWeights::kCotangent, 3, 0},
          {LaplacianWeights::kCotangent, 1, 0},
          {LaplacianWeights::kCotangent, 0, 0},
          {LaplacianWeights::kUniform, 1, 0},
          {LaplacianWeights::kUniform, 0, 0}};
}

RestorationChoice ChooseRestoration(const Eigen::Matrix3Xd& positions,
                                    const Eigen::Matrix3Xi& triangles,
                                    const EnergyOptions& energy_options,
                                    const std::vector<char>& fixed,
                                    const RestorationOptions& options,
                                    const StoppingRules& rules) {
  RestorationChoice choice;
  choice.candidates =
      options.candidates.empty() ? RestorationCandidates() : options.candidates;
  for (RestorationCandidate& candidate : choice.candidates)
    candidate.patch_error = 0;
  KnownPatches patches = SelectKnownPatches(positions, triangles, fixed,
                                            options.validation_patches);
  choice.depth = patches.depth;
  choice.patch_size = patches.patch_size;
  const std::vector<SolveRegion>& regions = patches.regions;
  choice.num_patches = static_cast<int>(regions.size());
  if (choice.num_patches == 0) return choice;
  // Each patch's mean distance for each candidate, the patches on
  // energy_options.num_threads threads (each patch on one).
  std::vector<std::vector<double>> errors(
      regions.size(), std::vector<double>(choice.candidates.size()));
  auto score = [&](size_t p) {
    const SolveRegion& region = regions[p];
    const MeshTopology topology = BuildTopology(region.mesh);
    EnergyOptions region_options = RegionEnergyOptions(energy_options);
    region_options.num_threads = 1;
    const WillmoreEnergy energy(topology, region_options);
    const SurfaceDistance distance(region.mesh);
    const double h =
        SummarizeEdgeLengths(region.mesh.positions, region.mesh.triangles)
            .median;
    int num_free = 0;
    for (char f : region.fixed) num_free += !f;
    StoppingRules quiet = rules;
    quiet.on_progress = nullptr;
    quiet.hand_over = nullptr;
    quiet.target_W = -1e300;
    // Each weighting's fair is the start of several candidates: solved
    // once per patch.
    std::map<LaplacianWeights, Eigen::Matrix3Xd> fairs;
    for (size_t k = 0; k < choice.candidates.size(); ++k) {
      RestorationOptions candidate = options;
      candidate.bilaplacian_start = false;
      candidate.start_weights = choice.candidates[k].start_weights;
      candidate.scale = choice.candidates[k].scale;
      auto fair = fairs.find(candidate.start_weights);
      if (fair == fairs.end()) {
        Eigen::Matrix3Xd start = region.mesh.positions;
        BiLaplacianFair(region.mesh.triangles, region.fixed,
                        candidate.start_weights, &start);
        fair = fairs.emplace(candidate.start_weights, std::move(start)).first;
      }
      Eigen::Matrix3Xd x = fair->second;
      RestoreFreeVertices(energy, region.mesh.triangles, region.fixed,
                          candidate, quiet, &x);
      double sum = 0;
      for (int v = 0; v < x.cols(); ++v)
        if (!region.fixed[v]) sum += distance(x.col(v));
      // A fair that failed leaves NaN, which never wins.
      errors[p][k] = std::isfinite(sum)
                         ? sum / (num_free * h)
                         : std::numeric_limits<double>::infinity();
    }
  };
  ScoreEachPatch(choice.num_patches, energy_options.num_threads, score);
  std::vector<double> error(choice.candidates.size(), 0);
  for (const std::vector<double>& patch : errors)
    for (size_t k = 0; k < patch.size(); ++k) error[k] += patch[k];
  for (size_t k = 0; k < choice.candidates.size(); ++k) {
    choice.candidates[k].patch_error = error[k] / choice.num_patches;
    if (choice.chosen < 0 || choice.candidates[k].patch_error <
                                 choice.candidates[choice.chosen].patch_error)
      choice.chosen = static_cast<int>(k);
  }
  return choice;
}

SolveSummary RestoreAlongNormals(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const RestorationOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions, RestorationChoice* choice) {
  const auto start = std::chrono::steady_clock::now();
  if (options.bilaplacian_start)
    CheckRestorationSelection(mesh.triangles, fixed);
  RestorationOptions used = options;
  RestorationChoice chosen;
  if (options.choose_by_patches && options.bilaplacian_start) {
    chosen = ChooseRestoration(*positions, mesh.triangles, energy_options,
                               fixed, options, rules);
    if (chosen.chosen >= 0) {
      used.start_weights = chosen.candidates[chosen.chosen].start_weights;
      used.scale = chosen.candidates[chosen.chosen].scale;
    }
    if (choice) *choice = chosen;
  }
  const double start_W = energy.Evaluate(*positions);
  const double input_angle =
      SmallestTriangleAngle(*positions, mesh.triangles, fixed);
  // The damaged positions of the free vertices, which the cotan fair's
  // weights read: a candidate tried after the chosen one starts from them.
  std::vector<int> free_vertices;
  for (int v = 0; v < positions->cols(); ++v)
    if (!fixed[v]) free_vertices.push_back(v);
  const Eigen::Matrix3Xd damaged = (*positions)(Eigen::all, free_vertices);
  auto restore_with = [&](const RestorationOptions& with, Eigen::Matrix3Xd* x) {
    return SolveOverFreeRegion(
        mesh, energy, energy_options, fixed, rules,
        [&with](const WillmoreEnergy& e, const Eigen::Matrix3Xi& triangles,
                const std::vector<char>& f, const StoppingRules& r,
                Eigen::Matrix3Xd* y) {
          return RestoreFreeVertices(e, triangles, f, with, r, y);
        },
        x);
  };
  SolveSummary summary = restore_with(used, positions);
  // The fair places the free vertices by its weights alone, and the flow
  // moves them along their normals, so neither evens out the triangles:
  // on regions drawn at random (restoration_benchmark --patch_seed=1..9)
  // 25 of 324 restorations, most of them the cotan fair itself, ended
  // below half the damaged region's smallest angle.  Relaxing them in
  // their tangent planes moves the surface only at second order.  On the
  // region's irregular triangles a step can also thin one, so the state
  // with the largest smallest angle is kept, and the steps end at the
  // floor.
  const double angle_floor = kSoundAngleFraction * input_angle;
  // Relaxes the free vertices of *x tangentially, up to relaxation_steps
  // steps, until the floor; keeps the state with the largest smallest angle
  // and appends what it did to *summary.  Returns that angle.
  auto relax_to_floor = [&](Eigen::Matrix3Xd* x, SolveSummary* solve) {
    double angle = SmallestTriangleAngle(*x, mesh.triangles, fixed);
    if (options.relaxation_steps == 0 || angle >= angle_floor) return angle;
    const double restored_W = solve->final_W;
    const double restored_angle = angle;
    // On the free vertices' region, which holds every triangle at a free
    // vertex (their stars, normals and angles are the mesh's), so that the
    // cost follows the region.
    SolveRegion region = ExtractSolveRegion(*x, mesh.triangles, fixed);
    Eigen::Matrix3Xd relaxed = region.mesh.positions;
    int steps = 0;
    for (int step = 1; step <= options.relaxation_steps && angle < angle_floor;
         ++step) {
      RelaxTangentially(region.mesh.triangles, region.fixed, 1, /*step=*/0.5,
                        &relaxed);
      const double relaxed_angle =
          SmallestTriangleAngle(relaxed, region.mesh.triangles, region.fixed);
      if (relaxed_angle > angle) {
        region.mesh.positions = relaxed;
        angle = relaxed_angle;
        steps = step;
      }
    }
    if (steps > 0) {
      for (size_t r = 0; r < region.mesh_vertex.size(); ++r) {
        if (!region.fixed[r])
          x->col(region.mesh_vertex[r]) = region.mesh.positions.col(r);
      }
      solve->final_W = energy.Evaluate(*x);
      char note[240];
      std::snprintf(note, sizeof(note),
                    "; then relaxed tangentially in %d steps, where a "
                    "triangle had fallen below half the damaged region's "
                    "smallest angle (%.3g -> %.3g degrees, W %.6g -> %.6g)",
                    steps, restored_angle * 180 / M_PI, angle * 180 / M_PI,
                    restored_W, solve->final_W);
      solve->message += note;
    }
    return angle;
  };
  const double angle = relax_to_floor(positions, &summary);
  // Still below the floor (the uniform fair, whose positions its own
  // Laplacian hardly moves: 3 of 324 regions drawn at random), the next
  // candidates are tried in the order of their patch errors, each relaxed
  // as above, and the first that keeps the floor is taken.
  if (options.relaxation_steps > 0 && angle < angle_floor &&
      chosen.chosen >= 0) {
    std::vector<int> order;
    for (int k = 0; k < static_cast<int>(chosen.candidates.size()); ++k)
      if (k != chosen.chosen) order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return chosen.candidates[a].patch_error <
             chosen.candidates[b].patch_error;
    });
    for (int k : order) {
      RestorationOptions with = used;
      with.start_weights = chosen.candidates[k].start_weights;
      with.scale = chosen.candidates[k].scale;
      Eigen::Matrix3Xd x = *positions;
      x(Eigen::all, free_vertices) = damaged;
      SolveSummary next = restore_with(with, &x);
      const double next_angle = relax_to_floor(&x, &next);
      if (next_angle < angle_floor) continue;
      char note[240];
      std::snprintf(note, sizeof(note),
                    "; %s ended below half the damaged region's smallest "
                    "angle (%.3g degrees), so %s was taken (patch error "
                    "%.3g h)",
                    Describe(chosen.candidates[chosen.chosen]).c_str(),
                    angle * 180 / M_PI, Describe(chosen.candidates[k]).c_str(),
                    chosen.candidates[k].patch_error);
      next.message += note;
      summary = next;
      *positions = x;
      if (choice) choice->chosen = k;
      break;
    }
  }
  // The damaged input's W, not the start's: what the restoration changed.
  summary.initial_W = start_W;
  // The choice on known patches included.
  summary.total_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return summary;
}

}  // namespace willmore
