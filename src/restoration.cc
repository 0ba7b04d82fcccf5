#include "willmore/restoration.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <thread>

#include "willmore/classical_smoothing.h"
#include "willmore/denoise.h"
#include "willmore/errors.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_measures.h"
#include "willmore/solve_region.h"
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
  along.relaxation_steps = 0;  // the vertices stay on their normal lines
  along.function_tolerance = options.function_tolerance;
  return Denoise(energy, triangles, fixed, along, rules, positions).solve;
}

// Vertex-to-triangle incidence, in compressed rows.
struct VertexTriangles {
  std::vector<int> start, triangles;
};

VertexTriangles IncidentTriangles(const Eigen::Matrix3Xi& triangles,
                                  int num_vertices) {
  VertexTriangles incidence;
  incidence.start.assign(num_vertices + 1, 0);
  for (int t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c) ++incidence.start[triangles(c, t) + 1];
  for (int v = 0; v < num_vertices; ++v)
    incidence.start[v + 1] += incidence.start[v];
  incidence.triangles.resize(incidence.start[num_vertices]);
  std::vector<int> next(incidence.start.begin(), incidence.start.end() - 1);
  for (int t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c)
      incidence.triangles[next[triangles(c, t)]++] = t;
  return incidence;
}

// Breadth-first ring distances over the mesh's edges from `sources` (at
// distance 0), no farther than `limit` rings; -1 beyond, or where `allowed`
// (if not empty) is 0.  Touches only what it reaches.
class RingSearch {
 public:
  RingSearch(const Eigen::Matrix3Xi& triangles,
             const VertexTriangles& incidence, int num_vertices)
      : triangles_(triangles), incidence_(incidence), ring_(num_vertices, -1) {}

  // The vertices reached, in order of distance.
  const std::vector<int>& Run(const std::vector<int>& sources, int limit,
                              const std::vector<char>& allowed = {}) {
    for (int v : reached_) ring_[v] = -1;
    reached_ = sources;
    for (int v : sources) ring_[v] = 0;
    for (size_t i = 0; i < reached_.size(); ++i) {
      const int v = reached_[i];
      if (ring_[v] == limit) continue;
      for (int k = incidence_.start[v]; k < incidence_.start[v + 1]; ++k) {
        for (int c = 0; c < 3; ++c) {
          const int w = triangles_(c, incidence_.triangles[k]);
          if (ring_[w] >= 0 || (!allowed.empty() && !allowed[w])) continue;
          ring_[w] = ring_[v] + 1;
          reached_.push_back(w);
        }
      }
    }
    return reached_;
  }
  int ring(int v) const { return ring_[v]; }

 private:
  const Eigen::Matrix3Xi& triangles_;
  const VertexTriangles& incidence_;
  std::vector<int> ring_;
  std::vector<int> reached_;
};

// True when v's triangles close around it: every neighbour lies on exactly
// two of them.
bool IsInteriorVertex(const Eigen::Matrix3Xi& triangles,
                      const VertexTriangles& incidence, int v) {
  std::vector<int> neighbours;
  for (int k = incidence.start[v]; k < incidence.start[v + 1]; ++k)
    for (int c = 0; c < 3; ++c) {
      const int w = triangles(c, incidence.triangles[k]);
      if (w != v) neighbours.push_back(w);
    }
  if (neighbours.empty()) return false;
  std::sort(neighbours.begin(), neighbours.end());
  for (size_t i = 0; i < neighbours.size();) {
    size_t j = i;
    while (j < neighbours.size() && neighbours[j] == neighbours[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return true;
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
  // The Willmore patch first: on an exact tie it is kept.
  return {{LaplacianWeights::kCotangent, inf, 0},
          {LaplacianWeights::kCotangent, 3, 0},
          {LaplacianWeights::kCotangent, 1, 0},
          {LaplacianWeights::kCotangent, 0, 0},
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
  const int n = static_cast<int>(positions.cols());
  const VertexTriangles incidence = IncidentTriangles(triangles, n);
  RingSearch search(triangles, incidence, n);
  // The depth: rings from the held vertices, within the free region.
  std::vector<int> free_vertices, rim;
  for (int v = 0; v < n; ++v) {
    if (fixed[v]) continue;
    free_vertices.push_back(v);
  }
  if (free_vertices.empty()) return choice;
  {
    std::vector<char> is_free(n, 0);
    for (int v : free_vertices) is_free[v] = 1;
    for (int v : free_vertices) {
      bool next_to_held = false;
      for (int k = incidence.start[v]; k < incidence.start[v + 1]; ++k)
        for (int c = 0; c < 3; ++c)
          next_to_held |= !is_free[triangles(c, incidence.triangles[k])];
      if (next_to_held) rim.push_back(v);
    }
    if (rim.empty()) return choice;
    for (int v : search.Run(rim, n, is_free))
      choice.depth = std::max(choice.depth, search.ring(v) + 1);
    // The largest connected part of the free region: several regions
    // restored at once are each a problem of their own size.
    std::vector<char> seen(n, 0);
    for (int v : free_vertices) {
      if (seen[v]) continue;
      const std::vector<int>& part = search.Run({v}, n, is_free);
      for (int w : part) seen[w] = 1;
      choice.patch_size =
          std::max(choice.patch_size, static_cast<int>(part.size()));
    }
  }
  // The patches' centres: interior vertices spread over the nearest ring at
  // least 2 depth + 3 rings from the region, so that a patch (at most
  // 2 depth rings around its centre) and the two held rings its fair reads
  // stay clear of the damaged positions.
  const int gap = 2 * choice.depth + 3;
  std::vector<int> ring;
  {
    const std::vector<int>& reached = search.Run(free_vertices, gap + 8);
    int nearest = -1;
    for (int v : reached) {
      const int r = search.ring(v);
      if (r < gap || (nearest >= 0 && r > nearest)) continue;
      if (!IsInteriorVertex(triangles, incidence, v)) continue;
      nearest = r;
      ring.push_back(v);
    }
  }
  std::vector<int> centres;
  if (!ring.empty()) centres.push_back(ring.front());
  while (static_cast<int>(centres.size()) < options.validation_patches) {
    // The ring vertex farthest from the centres so far.
    double farthest = 0;
    int pick = -1;
    for (int v : ring) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int c : centres) {
        nearest = std::min(nearest,
                           (positions.col(v) - positions.col(c)).squaredNorm());
      }
      if (nearest > farthest) {
        farthest = nearest;
        pick = v;
      }
    }
    if (pick < 0) break;
    centres.push_back(pick);
  }
  std::vector<SolveRegion> regions;
  std::vector<char> patch_fixed(n, 1);
  for (int centre : centres) {
    // As many free vertices as the region's largest part, the nearest to
    // the centre (rings of the mesh), at most 2 depth rings out.
    std::vector<int> ball;
    for (int v : search.Run({centre}, gap - 3)) {
      if (static_cast<int>(ball.size()) == choice.patch_size) break;
      if (IsInteriorVertex(triangles, incidence, v)) ball.push_back(v);
    }
    for (int v : ball) patch_fixed[v] = 0;
    regions.push_back(ExtractSolveRegion(positions, triangles, patch_fixed));
    for (int v : ball) patch_fixed[v] = 1;
  }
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
    for (size_t k = 0; k < choice.candidates.size(); ++k) {
      RestorationOptions candidate = options;
      candidate.bilaplacian_start = true;
      candidate.start_weights = choice.candidates[k].start_weights;
      candidate.scale = choice.candidates[k].scale;
      Eigen::Matrix3Xd x = region.mesh.positions;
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
  int num_threads = energy_options.num_threads > 0
                        ? energy_options.num_threads
                        : static_cast<int>(std::thread::hardware_concurrency());
  num_threads = std::clamp(num_threads, 1, choice.num_patches);
  std::atomic<size_t> next_patch{0};
  auto work = [&] {
    for (size_t p = next_patch++; p < regions.size(); p = next_patch++)
      score(p);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < num_threads; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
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
  if (options.choose_by_patches && options.bilaplacian_start) {
    const RestorationChoice chosen = ChooseRestoration(
        *positions, mesh.triangles, energy_options, fixed, options, rules);
    if (chosen.chosen >= 0) {
      used.start_weights = chosen.candidates[chosen.chosen].start_weights;
      used.scale = chosen.candidates[chosen.chosen].scale;
    }
    if (choice) *choice = chosen;
  }
  const double start_W = energy.Evaluate(*positions);
  SolveSummary summary = SolveOverFreeRegion(
      mesh, energy, energy_options, fixed, rules,
      [&used](const WillmoreEnergy& e, const Eigen::Matrix3Xi& triangles,
              const std::vector<char>& f, const StoppingRules& r,
              Eigen::Matrix3Xd* x) {
        return RestoreFreeVertices(e, triangles, f, used, r, x);
      },
      positions);
  // The damaged input's W, not the start's: what the restoration changed.
  summary.initial_W = start_W;
  // The choice on known patches included.
  summary.total_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return summary;
}

}  // namespace willmore
