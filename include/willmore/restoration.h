// Restoration of a damaged region: a patch over the free vertices, rebuilt
// from the held surroundings, whose triangles stay sound.
//
// 1. The free vertices start from the bi-Laplacian fair of the region
//    (classical_smoothing.h, CGAL's `fair`): a smooth surface that joins
//    the held surroundings.
// 2. Willmore flow from there for the time (scale h)^2 (h the median edge
//    length), in `rounds` backward-Euler steps with every free vertex moving
//    along the line through it in the direction of its area-weighted normal
//    (LBFGS over one offset a vertex, willmore/denoise.h), the normals
//    recomputed between steps.  An infinite scale minimises W along the
//    normals (the region's Willmore patch); 0 keeps the fair.
// 3. By default the fair's weights and the scale are chosen on data: each
//    candidate (RestorationCandidates) restores known patches of the
//    region's size nearby, and the one that rebuilds them closest is used
//    (ChooseRestoration).
//
// Why, measured by tools/restoration_benchmark --cases=patches (noisy and
// scarred patches of camel-head, spot, the elephant and the bunny; mean
// distance of the free vertices to the truth).  W sees circles, not
// lengths, so minimised over free positions it slides vertices until an
// edge vanishes; along the normals the triangles keep the fair's shape and
// every solve converges.  No one prior wins everywhere: the Willmore patch
// is the closest on spot and the bunny (0.42 h against the cotan fair's
// 0.67 h), the uniform fair on camel-head (0.23 h against the Willmore
// patch's 0.37-0.47 h), and a short flow on the elephant.  Chosen on known
// patches, the restoration is as close as the cotan fair or closer in 10
// of the 12 cases at 7% of the diagonal and 32 of 36 at 5, 7 and 10%, the
// cases it was tuned on; on 324 cases drawn elsewhere (--patch_seed) in
// 229 (234 before its triangles were kept sound, below), and 11% closer
// on average (docs/restoration.md).  It costs about ten times one
// restoration.
#ifndef WILLMORE_RESTORATION_H_
#define WILLMORE_RESTORATION_H_

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "willmore/classical_smoothing.h"
#include "willmore/mesh.h"
#include "willmore/solve_summary.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// One way to restore a region: the weights of its bi-Laplacian start and
// the flow's scale (0: the fair alone), with the mean distance at which it
// rebuilt the known patches, in median edge lengths.
struct RestorationCandidate {
  LaplacianWeights start_weights = LaplacianWeights::kCotangent;
  double scale = 0;
  double patch_error = 0;
};

struct RestorationOptions {
  bool bilaplacian_start = true;
  LaplacianWeights start_weights = LaplacianWeights::kCotangent;
  // The flow's time is (scale h)^2; infinity: W minimised along the normals;
  // 0: the bi-Laplacian fair alone.
  double scale = std::numeric_limits<double>::infinity();
  int rounds = 3;
  // LBFGS iterations per round, and its relative tolerance on W.
  int max_iterations = 100;
  double function_tolerance = 1e-8;
  // Choose start_weights and scale among RestorationCandidates() by
  // restoring `validation_patches` known patches of the region's size
  // around it (ChooseRestoration); false: use them as given.
  bool choose_by_patches = true;
  int validation_patches = 4;
  // The candidates ChooseRestoration compares (empty: all of
  // RestorationCandidates()); each solved with `rounds` and
  // `max_iterations` above.
  std::vector<RestorationCandidate> candidates;
  // RestoreAlongNormals: where the restored region has a triangle below
  // kSoundAngleFraction of the damaged region's smallest angle, up to this
  // many steps of RelaxTangentially (step 0.5) follow, until that floor;
  // the state with the largest smallest angle is kept.  Where it is still
  // below, the other candidates are tried in the order of their patch
  // errors, each relaxed the same way, and the first that keeps the floor
  // is taken (on 324 regions drawn at random, 3 stayed below after the
  // relaxation; none does now).  0: neither.
  int relaxation_steps = 30;
};

// In words: "the Willmore patch (from the cotan fair)", "the flow for
// (3 h)^2 from the cotan fair", "the uniform fair alone".
std::string Describe(const RestorationCandidate& candidate);

// The ways ChooseRestoration compares: the Willmore patch (the cotan fair,
// then W minimised along the normals), the flow from the cotan fair for
// (3 h)^2 and h^2, the cotan fair alone, the flow from the uniform fair for
// h^2 and the uniform fair alone.
std::vector<RestorationCandidate> RestorationCandidates();

struct RestorationChoice {
  // Rings from the held vertices to the deepest free vertex: the patches'
  // radius.
  int depth = 0;
  // The vertices a patch frees: those of the region's largest connected
  // part.
  int patch_size = 0;
  int num_patches = 0;
  std::vector<RestorationCandidate> candidates;
  // Into candidates; -1 when no patch fits (the options are then kept).
  int chosen = -1;
};

// Which prior rebuilds this mesh best near the region, measured on data.
// Up to options.validation_patches centres are spread (farthest first) over
// the nearest ring of interior vertices at least 2 depth + 3 rings from the
// free region.  Around each, as many interior vertices as the region's
// largest connected part frees, the nearest in rings, are freed and
// restored by every candidate; the candidate whose free vertices come
// closest, on average, to the surface they were taken from is chosen.  A
// restoration discards the region's positions, so each patch poses the
// region's problem on true data.  Each patch costs what the region costs
// (solve_region.h); nothing is moved.
RestorationChoice ChooseRestoration(const Eigen::Matrix3Xd& positions,
                                    const Eigen::Matrix3Xi& triangles,
                                    const EnergyOptions& energy_options,
                                    const std::vector<char>& fixed,
                                    const RestorationOptions& options,
                                    const StoppingRules& rules);

// Every candidate in words with its mean patch distance, for a log line:
// "the Willmore patch (from the cotan fair) 0.429, ..." (3 digits).
std::string DescribePatchErrors(const RestorationChoice& choice);

// True when `options` can be used; otherwise false with the reason.
bool ValidateRestorationOptions(const RestorationOptions& options,
                                std::string* why);

// Throws OptionsError when a part of the free region (fixed[v] == 0) has
// no held vertex around it (FreeVerticesWithoutHeldSurroundings): the
// restoration's bi-Laplacian start is singular there.
void CheckRestorationSelection(const Eigen::Matrix3Xi& triangles,
                               const std::vector<char>& fixed);

// Restores the free vertices (fixed[v] == 0) of `mesh` at `positions`, over
// their solve region when that is exact (solve_region.h), with the
// candidate ChooseRestoration picks when options.choose_by_patches (and
// reports in *choice, if given); where a triangle at a free vertex ends
// below kSoundAngleFraction of the input's smallest there, the free
// vertices are relaxed tangentially (options.relaxation_steps), or another
// candidate is taken, and the summary's message says so (*choice then
// names the candidate taken).  W in the summary is the whole mesh's.
SolveSummary RestoreAlongNormals(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const RestorationOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions, RestorationChoice* choice = nullptr);

}  // namespace willmore

#endif  // WILLMORE_RESTORATION_H_
