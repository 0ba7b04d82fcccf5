#include "willmore/fill_holes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "known_patches.h"
#include "willmore/mesh_distance.h"
#include "willmore/mesh_measures.h"
#include "willmore/restoration.h"
#include "willmore/solve_region.h"
#include "willmore/tangential_relaxation.h"

namespace willmore {
namespace {

// The region with its free vertices' triangles cut out, the free vertices
// dropped: a known hole, whose truth is the region itself.  `loops` gets
// the cut's loops (not the region's own margin).
TriangleMesh CutKnownHole(const SolveRegion& region, MeshTopology* topology,
                          std::vector<int>* loops) {
  const Eigen::Matrix3Xi& triangles = region.mesh.triangles;
  const int n = region.mesh.num_vertices();
  std::vector<int> index(n, -1);
  std::vector<char> at_cut(n, 0);
  std::vector<int> kept;
  for (int t = 0; t < triangles.cols(); ++t) {
    bool cut = false;
    for (int c = 0; c < 3; ++c) cut |= !region.fixed[triangles(c, t)];
    if (cut) {
      for (int c = 0; c < 3; ++c) at_cut[triangles(c, t)] = 1;
    } else {
      kept.push_back(t);
    }
  }
  TriangleMesh cut;
  cut.triangles.resize(3, static_cast<Eigen::Index>(kept.size()));
  int num_kept = 0;
  std::vector<int> source;
  for (size_t k = 0; k < kept.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const int v = triangles(c, kept[k]);
      if (index[v] < 0) {
        index[v] = num_kept++;
        source.push_back(v);
      }
      cut.triangles(c, static_cast<Eigen::Index>(k)) = index[v];
    }
  }
  cut.positions.resize(3, num_kept);
  for (int v = 0; v < num_kept; ++v)
    cut.positions.col(v) = region.mesh.positions.col(source[v]);
  *topology = BuildTopology(cut);
  loops->clear();
  for (int l = 0; l < topology->num_boundary_loops(); ++l) {
    const std::vector<int>& loop = topology->boundary_loops[l];
    if (std::any_of(loop.begin(), loop.end(),
                    [&](int v) { return at_cut[source[v]]; }))
      loops->push_back(l);
  }
  return cut;
}

// Known holes' fills: known patches of the new vertices' size nearby
// (cut_hole_patches of them) cut out and filled as the holes are, once
// with each trial, each fill measured against the surface cut away (mean
// distance in median edges) at its new vertices and, with
// measure_triangles, at its added triangles' corners and centroids (which
// sees the sag of the chords).
struct CutHoleFills {
  int depth = 0;
  int patch_size = 0;
  // [patch][trial]; NaN where the hole or that fill tells nothing (the
  // ball leaves a vertex with two fans, the cut has more than one loop, the
  // fill throws, or it adds no vertex or no triangle to measure), infinity
  // where the fill failed (NaN positions), which never wins.
  std::vector<std::vector<double>> at_vertices, at_triangles;
};

CutHoleFills FillCutHoles(const TriangleMesh& filled,
                          const std::vector<char>& fixed,
                          const FillOptions& options,
                          const std::vector<FillOptions>& trials,
                          bool measure_triangles) {
  CutHoleFills fills;
  const KnownPatches patches = SelectKnownPatches(
      filled.positions, filled.triangles, fixed, options.cut_hole_patches);
  fills.depth = patches.depth;
  fills.patch_size = patches.patch_size;
  const double unusable = std::numeric_limits<double>::quiet_NaN();
  const size_t num_trials = trials.size();
  fills.at_vertices.assign(patches.regions.size(),
                           std::vector<double>(num_trials, unusable));
  fills.at_triangles = fills.at_vertices;
  if (patches.regions.empty()) return fills;
  EnergyOptions energy = RegionEnergyOptions(options.energy);
  energy.num_threads = 1;
  StoppingRules rules = options.rules;
  rules.on_progress = nullptr;
  rules.hand_over = nullptr;
  rules.target_W = -1e300;
  const double inf = std::numeric_limits<double>::infinity();
  auto score = [&](size_t p) {
    const SolveRegion& region = patches.regions[p];
    MeshTopology topology;
    std::vector<int> loops;
    TriangleMesh cut;
    try {
      cut = CutKnownHole(region, &topology, &loops);
    } catch (const std::invalid_argument&) {
      return;  // BuildTopology: not a manifold
    }
    if (loops.size() != 1) return;
    const SurfaceDistance distance(region.mesh);
    const double h =
        SummarizeEdgeLengths(region.mesh.positions, region.mesh.triangles)
            .median;
    for (size_t k = 0; k < num_trials; ++k) {
      FillOptions trial = trials[k];
      trial.choose_by_patches = false;
      trial.energy = energy;
      trial.rules = rules;
      FillResult fill;
      try {
        fill = FillHoles(cut, topology, loops, trial);
      } catch (const std::exception&) {
        continue;
      }
      double sum = 0;
      int num_new = 0;
      for (int v = 0; v < fill.mesh.num_vertices(); ++v) {
        if (!fill.new_vertex[v]) continue;
        sum += distance(fill.mesh.positions.col(v));
        ++num_new;
      }
      if (num_new > 0)
        fills.at_vertices[p][k] =
            std::isfinite(sum) ? sum / (num_new * h) : inf;
      if (!measure_triangles) continue;
      const DistanceStatistics d = TriangleDistances(
          fill.mesh, AddedTriangles(fill.mesh, cut), distance);
      if (d.samples > 0)
        fills.at_triangles[p][k] = std::isfinite(d.mean) ? d.mean / h : inf;
    }
  };
  ScoreEachPatch(static_cast<int>(patches.regions.size()),
                 options.energy.num_threads, score);
  return fills;
}

// The choice between two trials' fills by one measure ([patch][2], from
// CutHoleFills): their mean errors over the holes where both tell
// something, as candidates 0 and 1, and 1 chosen where it is lower; chosen
// -1 without such a hole.
RestorationChoice CompareFills(
    const CutHoleFills& fills,
    const std::vector<std::array<double, 2>>& errors) {
  RestorationChoice choice;
  const double inf = std::numeric_limits<double>::infinity();
  choice.candidates = {{LaplacianWeights::kCotangent, inf, 0},
                       {LaplacianWeights::kCotangent, 0, 0}};
  choice.depth = fills.depth;
  choice.patch_size = fills.patch_size;
  std::array<double, 2> sum = {0, 0};
  for (const std::array<double, 2>& patch : errors) {
    if (std::isnan(patch[0]) || std::isnan(patch[1])) continue;
    ++choice.num_patches;
    for (int k = 0; k < 2; ++k) sum[k] += patch[k];
  }
  if (choice.num_patches == 0) return choice;
  for (int k = 0; k < 2; ++k)
    choice.candidates[k].patch_error = sum[k] / choice.num_patches;
  choice.chosen =
      choice.candidates[1].patch_error < choice.candidates[0].patch_error;
  return choice;
}

// Trial a of `first` and trial b of `second`, patch by patch, in one of
// the two measures (both fills of the same known holes).
std::vector<std::array<double, 2>> PairOfTrials(
    const std::vector<std::vector<double>>& first, int a,
    const std::vector<std::vector<double>>& second, int b) {
  std::vector<std::array<double, 2>> pair(first.size());
  for (size_t p = 0; p < first.size(); ++p)
    pair[p] = {first[p][a], second[p][b]};
  return pair;
}

// Every vertex but the new ones held.
std::vector<char> HeldVertices(const std::vector<char>& new_vertex) {
  std::vector<char> held(new_vertex.size());
  for (size_t v = 0; v < held.size(); ++v) held[v] = !new_vertex[v];
  return held;
}

// Triangulates the loops, refines the patches at `density` (Liepa's
// alpha), welds the pinches and starts the new vertices from the
// bi-Laplace solution: result's mesh, patches, output_index and
// new_vertex, with the filled mesh's topology in *filled; the
// triangulation's and the refinement's time is added to
// result->triangulation_seconds.
void BuildPatches(const TriangleMesh& mesh, const MeshTopology& topology,
                  const std::vector<int>& loops, const FillOptions& options,
                  double density, FillResult* result, MeshTopology* filled) {
  const auto start = std::chrono::steady_clock::now();
  result->mesh = mesh;
  result->patches =
      TriangulateHoles(topology, loops, &result->mesh, options.weld_pinches);
  if (options.refine) {
    RefinementOptions refinement = options.refinement;
    refinement.density = density;
    RefineHolePatches(topology, refinement, &result->patches, &result->mesh);
  }
  result->output_index = RemoveWeldedCopies(&result->patches, &result->mesh);
  result->output_index.resize(mesh.num_vertices());  // the input's alone
  result->triangulation_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  *filled = BuildTopology(result->mesh);
  result->new_vertex.assign(result->mesh.num_vertices(), 0);
  for (const HolePatch& patch : result->patches) {
    for (int v : patch.new_vertices) result->new_vertex[v] = 1;
  }
  InitialFairing(*filled, result->new_vertex, &result->mesh);
}

}  // namespace

FillResult FillHoles(const TriangleMesh& mesh, const MeshTopology& topology,
                     const std::vector<int>& loops,
                     const FillOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FillResult result;
  MeshTopology filled;
  BuildPatches(mesh, topology, loops, options, options.refinement.density,
               &result, &filled);
  const bool any_new =
      std::count(result.new_vertex.begin(), result.new_vertex.end(), 1) > 0;
  std::vector<char> fixed = HeldVertices(result.new_vertex);
  bool by_fair = false;
  std::string why;
  if (options.fair && any_new) {
    if (options.choose_by_patches) {
      result.choice = ChooseRestoration(
          result.mesh.positions, result.mesh.triangles, options.energy, fixed,
          options.choice_options, options.rules);
    }
    // The cotan fair against the Willmore candidates (FillOptions::
    // choice_options names only these two by default): the uniform fair's
    // figures on the mesh's own triangles say little of the fill's new
    // ones (a regular grid rebuilds a quadratic exactly under it, the new
    // triangles do not).
    int chosen = -1, cotan = -1;
    for (size_t k = 0;
         result.choice.chosen >= 0 && k < result.choice.candidates.size();
         ++k) {
      const RestorationCandidate& c = result.choice.candidates[k];
      if (c.scale > 0 &&
          (chosen < 0 ||
           c.patch_error < result.choice.candidates[chosen].patch_error)) {
        chosen = static_cast<int>(k);
      }
      if (c.scale == 0 && c.start_weights == LaplacianWeights::kCotangent)
        cotan = static_cast<int>(k);
    }
    if (chosen >= 0 && cotan >= 0 &&
        result.choice.candidates[cotan].patch_error <
            result.choice.candidates[chosen].patch_error) {
      chosen = cotan;
    }
    result.choice.chosen = chosen;
    by_fair = chosen >= 0 && result.choice.candidates[chosen].scale == 0;
    if (by_fair) {
      why = Describe(result.choice.candidates[chosen]) +
            ", which rebuilt known patches nearby closer than W";
    }
    CutHoleFills cut_hole_fills;  // the second test's, when it runs
    if (chosen >= 0 && !by_fair && options.cut_hole_patches > 0) {
      // W rebuilt the known patches closer on the mesh's own triangles; it
      // must also fill known holes cut nearby closer (FillOptions::
      // cut_hole_patches).
      FillOptions with_w = options;
      with_w.denser_density = 0;
      FillOptions with_fair = with_w;
      with_fair.force_cotan_fair = true;
      // The triangles measured too where the density test will reuse the
      // fills.
      cut_hole_fills =
          FillCutHoles(result.mesh, fixed, options, {with_w, with_fair},
                       options.refine &&
                           options.denser_density > options.refinement.density);
      result.cut_hole_choice = CompareFills(
          cut_hole_fills, PairOfTrials(cut_hole_fills.at_vertices, 0,
                                       cut_hole_fills.at_vertices, 1));
      if (result.cut_hole_choice.chosen == 1) {
        by_fair = true;
        why =
            "the cotan fair alone, which filled known holes cut nearby "
            "closer than W";
      }
    }
    if (options.force_cotan_fair) {
      by_fair = true;
      why = "the cotan fair alone (FillOptions::force_cotan_fair)";
    }
    // The density of the patches, chosen on known holes cut nearby (the
    // second test's, when it ran), filled as these will be
    // (FillOptions::denser_density).  Where the first test chose the fair,
    // only for small patches (FillOptions::denser_fair_patch_size): the
    // shark's large ones keep their cost.
    const bool second_test_ran = result.cut_hole_choice.num_patches > 0;
    const bool small_fair =
        chosen >= 0 && by_fair && !second_test_ran &&
        result.choice.patch_size <= options.denser_fair_patch_size;
    if (options.refine && options.cut_hole_patches > 0 &&
        (second_test_ran || small_fair) &&
        options.denser_density > options.refinement.density) {
      FillOptions as_chosen = options;
      as_chosen.denser_density = 0;
      as_chosen.force_cotan_fair = by_fair;
      FillOptions denser = as_chosen;
      denser.refinement.density = options.denser_density;
      if (second_test_ran) {
        // The second test filled these holes as chosen already (trial 1
        // the fair, 0 W): only the denser fills are new.
        const CutHoleFills dense =
            FillCutHoles(result.mesh, fixed, options, {denser}, true);
        result.density_choice = CompareFills(
            dense, PairOfTrials(cut_hole_fills.at_triangles, by_fair ? 1 : 0,
                                dense.at_triangles, 0));
      } else {
        const CutHoleFills both = FillCutHoles(result.mesh, fixed, options,
                                               {as_chosen, denser}, true);
        result.density_choice = CompareFills(
            both, PairOfTrials(both.at_triangles, 0, both.at_triangles, 1));
      }
      if (result.density_choice.chosen == 1 &&
          result.density_choice.candidates[1].patch_error <
              options.denser_margin *
                  result.density_choice.candidates[0].patch_error) {
        BuildPatches(mesh, topology, loops, options, options.denser_density,
                     &result, &filled);
        fixed = HeldVertices(result.new_vertex);
        result.refined_denser = true;
      }
    }
  }
  const WillmoreEnergy energy(filled, options.energy);
  if (options.fair && any_new) {
    // Only the patches and the rings around them enter the solve: the
    // fairing's cost follows the holes, not the mesh (solve_region.h).
    auto fair_along_normals = [&]() {
      RestorationOptions along;
      along.bilaplacian_start = false;  // InitialFairing gave it
      along.scale = std::numeric_limits<double>::infinity();  // W's minimum
      return RestoreAlongNormals(result.mesh, energy, options.energy, fixed,
                                 along, options.rules, &result.mesh.positions);
    };
    // Below this fraction of the start's smallest angle a triangle at a
    // new vertex counts as degenerating (solve_summary.h).  Only the
    // triangles with a new corner are measured: the check costs what the
    // holes cost, not the mesh.
    std::vector<int> at_new;
    for (int t = 0; t < result.mesh.num_triangles(); ++t) {
      for (int c = 0; c < 3; ++c) {
        if (result.new_vertex[result.mesh.triangles(c, t)]) {
          at_new.push_back(t);
          break;
        }
      }
    }
    const Eigen::Matrix3Xi patch_triangles = result.mesh.triangles(
        Eigen::all,
        Eigen::Map<const Eigen::VectorXi>(
            at_new.data(), static_cast<Eigen::Index>(at_new.size())));
    const Eigen::Matrix3Xd start = result.mesh.positions;
    const double angle_floor =
        kSoundAngleFraction * SmallestTriangleAngle(start, patch_triangles);
    auto sound = [&]() {
      return SmallestTriangleAngle(result.mesh.positions, patch_triangles) >=
             angle_floor;
    };
    // Remedy 2 below: the patches relaxed tangentially where a fairing
    // thinned a triangle below the floor (it moves the surface only at
    // second order in the edge length).
    auto relax_if_thin = [&]() {
      if (options.relax_rounds == 0 || sound()) return;
      const double faired_W = result.fairing.final_W;
      RelaxTangentially(result.mesh.triangles, fixed, options.relaxation_steps,
                        /*step=*/0.5, &result.mesh.positions);
      result.fairing.final_W = energy.Evaluate(result.mesh.positions);
      result.relaxed_tangentially = true;
      char note[160];
      std::snprintf(note, sizeof(note),
                    "; then relaxed tangentially in %d steps, where the "
                    "fairing had thinned a triangle below half the start's "
                    "smallest angle (W %.6g -> %.6g)",
                    options.relaxation_steps, faired_W, result.fairing.final_W);
      result.fairing.message += note;
    };
    if (by_fair) {
      RestorationOptions fair;
      fair.choose_by_patches = false;
      fair.start_weights = LaplacianWeights::kCotangent;
      fair.scale = 0;
      result.fairing =
          RestoreAlongNormals(result.mesh, energy, options.energy, fixed, fair,
                              options.rules, &result.mesh.positions);
      result.fairing.message = why;
      result.filled_by_fair = true;
      // The fair moves the vertices freely too; where it thins a triangle
      // below the floor of sound triangles (measured: none of the 11 fills
      // of docs/restoration.md that took it), it is relaxed as W's would be.
      relax_if_thin();
    } else if (options.along_normals) {
      result.fairing = fair_along_normals();
    } else {
      // W sees circles, not lengths: over free positions it thins a
      // patch's triangles, with an edge shrinking to the collapse guard or
      // without one (elephant.off with 8 holes cut, tools/cut_holes.py
      // --rings=3 --seed=3: from 13.1 degrees in the start to 0.24).  A
      // triangle below kSoundAngleFraction of the start's smallest angle
      // counts as degenerating, and the remedies follow in turn:
      //  1. at the collapse guard, rounds that each end at that angle, with
      //     a tangential relaxation between (as minimize does);
      //  2. a fairing that converged on thinner triangles all the same is
      //     relaxed tangentially, which moves the surface only at second
      //     order in the edge length;
      //  3. what is still below the floor (a thin triangle at the rim,
      //     which the relaxation cannot reach) is faired again from the
      //     bi-Laplace start along the normals, as is a fairing stopped at
      //     the guard with the rounds switched off.
      // Refairing every such patch along the normals instead lost on the
      // smooth meshes (spot, the double torus) what it won on the scans
      // (docs/restoration.md).
      result.fairing = MinimizeRelaxingOnCollapse(
          result.mesh, energy, options.energy, fixed, options.solver,
          options.rules, options.relax_rounds, &result.mesh.positions);
      relax_if_thin();
      const bool guarded =
          options.relax_rounds == 0 &&
          result.fairing.termination == Termination::kEdgeCollapse;
      if (options.fall_back_along_normals && (guarded || !sound())) {
        const std::string why = result.fairing.message;
        result.mesh.positions = start;
        result.fairing = fair_along_normals();
        result.relaxed_tangentially = false;
        result.fell_back_along_normals = true;
        result.fairing.message =
            "faired along the normals, since the fairing over free "
            "positions degenerated a triangle (" +
            why + ")" +
            (result.fairing.message.empty() ? ""
                                            : "; " + result.fairing.message);
      }
    }
  } else {
    result.fairing.termination = Termination::kConvergence;
    result.fairing.message =
        options.fair ? "no new vertex to fair" : "fairing switched off";
    result.fairing.initial_W = result.fairing.final_W =
        energy.Evaluate(result.mesh.positions);
  }
  result.fairing.total_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

int FindOuterBorder(const TriangleMesh& mesh, const MeshTopology& topology,
                    double area_fraction, double* spanned_fraction) {
  if (spanned_fraction) *spanned_fraction = 0;
  const int num_loops = topology.num_boundary_loops();
  if (num_loops == 0) return -1;
  int longest = 0;
  size_t total = 0;
  for (int l = 0; l < num_loops; ++l) {
    total += topology.boundary_loops[l].size();
    if (topology.boundary_loops[l].size() >
        topology.boundary_loops[longest].size()) {
      longest = l;
    }
  }
  const std::vector<int>& loop = topology.boundary_loops[longest];
  if (2 * loop.size() <= total) return -1;
  Eigen::Vector3d vector_area = Eigen::Vector3d::Zero();
  for (size_t s = 0; s < loop.size(); ++s) {
    vector_area += mesh.positions.col(loop[s]).cross(
        mesh.positions.col(loop[(s + 1) % loop.size()]));
  }
  const double area = SurfaceArea(mesh.positions, mesh.triangles);
  const double fraction = area > 0 ? 0.5 * vector_area.norm() / area : 0;
  if (spanned_fraction) *spanned_fraction = fraction;
  return fraction >= area_fraction ? longest : -1;
}

double LargestDihedralJump(const MeshTopology& original, int loop,
                           const TriangleMesh& mesh, const MeshTopology& filled,
                           const std::vector<int>& output_index) {
  auto output = [&](int v) {
    return output_index.empty() ? v : output_index[v];
  };
  // Input vertices keep their order, so the new ones follow them.
  int first_new = original.num_vertices;
  if (!output_index.empty()) {
    first_new = 1 + *std::max_element(output_index.begin(), output_index.end());
  }
  // The loop in the filled mesh's vertices: a welded point is one vertex
  // that the loop visits twice, with the edges of both copies.
  const std::vector<int>& input_loop = original.boundary_loops[loop];
  const int n = static_cast<int>(input_loop.size());
  std::unordered_map<int, std::vector<int>> inputs_of;  // loop vertices
  std::unordered_set<std::uint64_t> loop_edges;
  auto key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) |
           static_cast<std::uint32_t>(b);
  };
  for (int s = 0; s < n; ++s) {
    inputs_of[output(input_loop[s])].push_back(input_loop[s]);
    loop_edges.insert(
        key(output(input_loop[s]), output(input_loop[(s + 1) % n])));
  }
  // The dihedral angle of every edge of the filled mesh at a loop vertex,
  // split into loop edges and the others of the original surface.
  std::unordered_map<int, double> around_sum;
  std::unordered_map<int, int> around_count;
  std::vector<std::pair<std::array<int, 2>, double>> border;
  const Eigen::Matrix3Xd& x = mesh.positions;
  for (const Diamond& d : filled.diamonds) {
    const int i = d.i(), j = d.j();
    const bool i_on = inputs_of.count(i) > 0, j_on = inputs_of.count(j) > 0;
    if (!i_on && !j_on) continue;
    const double angle =
        DihedralAngle(x.col(i), x.col(j), x.col(d.l()), x.col(d.k()));
    if (loop_edges.count(key(i, j))) {
      border.push_back({{i, j}, angle});
      continue;
    }
    // Edges into the patch are not "the surface around it".
    const int v = i_on ? i : j;
    const int other_end = i_on ? j : i;
    if (other_end >= first_new) continue;
    bool original_edge = false;
    for (int input : inputs_of[v]) {
      for (int r = original.ring_offsets[input];
           r < original.ring_offsets[input + 1]; ++r) {
        original_edge |= output(original.ring_neighbors[r]) == other_end;
      }
    }
    if (!original_edge) continue;
    for (int end : {i, j}) {
      if (inputs_of.count(end)) {
        around_sum[end] += angle;
        ++around_count[end];
      }
    }
  }
  double largest = 0;
  for (const auto& [edge, angle] : border) {
    double sum = 0;
    int count = 0;
    for (int end : edge) {
      sum += around_sum[end];
      count += around_count[end];
    }
    if (count == 0) continue;
    largest = std::max(largest, std::abs(angle - sum / count));
  }
  return largest;
}

}  // namespace willmore
