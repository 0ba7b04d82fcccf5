// The whole hole filling of `willmore fill`: triangulate, refine, start from
// the bi-Laplace solution, then minimise W over the new vertices with every
// other vertex held (G1 to the surroundings).  The stages are in
// hole_filling.h.
#ifndef WILLMORE_FILL_HOLES_H_
#define WILLMORE_FILL_HOLES_H_

#include <cmath>
#include <limits>
#include <vector>

#include "willmore/hole_filling.h"
#include "willmore/minimizer.h"
#include "willmore/restoration.h"

namespace willmore {

struct FillOptions {
  // LBFGS in the bi-Laplace-preconditioned variables: the fastest and
  // lowest on the shark and the elephant (README, "willmore fill").
  // The fairing ends when its last 10 iterations lowered W by less than
  // 1e-2 of its decrease so far (docs/restoration.md: the shark's 84
  // iterations become 20, the distances to the truth stay to two digits).
  FillOptions() {
    solver.solver = SolverKind::kPreconditionedLbfgs;
    rules.progress_window = 10;
    rules.progress_tolerance = 1e-2;
    choice_options.validation_patches = 2;
    choice_options.rounds = 1;
    choice_options.candidates = {{LaplacianWeights::kCotangent,
                                  std::numeric_limits<double>::infinity(), 0},
                                 {LaplacianWeights::kCotangent, 0, 0}};
  }

  // Weld the copies of a point that a loop passes twice (TriangulateHoles):
  // the elephant's 65 such copies brought it from 4.1e-4 to 5.1e-5 of the
  // diagonal from the truth (docs/restoration.md).  The filled mesh then
  // lacks the welded copies (FillResult::output_index).
  bool weld_pinches = true;
  bool refine = true;
  RefinementOptions refinement;
  // Minimise W over the new vertices; otherwise stop at the bi-Laplace
  // start.
  bool fair = true;
  // Fair by minimising W along the normals from the bi-Laplace start
  // (restoration.h) instead of over free positions with `solver`.
  bool along_normals = false;
  // Where the fairing over free positions thins a triangle at a new vertex
  // below kSoundAngleFraction of the start's smallest angle (W sees
  // circles, not lengths), in turn: at the collapse guard, go on in at
  // most relax_rounds rounds that end at that floor with a tangential
  // relaxation between (MinimizeRelaxingOnCollapse); a fairing that
  // converged on thinner triangles all the same is relaxed tangentially
  // in relaxation_steps steps (RelaxTangentially, step 0.5); and what is
  // still below the floor is faired again from the bi-Laplace start along
  // the normals (fall_back_along_normals).  relax_rounds = 0 and no
  // fallback keep the fairing over free positions as it ends.  Measured
  // (docs/restoration.md): of 24 fills of 8 holes cut into six shared
  // meshes, 14 had thinned a triangle below the floor, 9 of them below 1.3
  // degrees; now every one keeps 9.2 degrees or more, 10 come closer to the
  // truth and 4 go farther, by up to 3.5%.  Single holes cut into the
  // elephant pay more: their mean distance rose by 10%.
  int relax_rounds = 100;
  int relaxation_steps = 10;
  bool fall_back_along_normals = true;
  // Before fairing, compare the Willmore patch with the cotan bi-Laplacian
  // fair on known patches of the new vertices' size nearby
  // (ChooseRestoration, restoration.h, with choice_options); where the
  // cotan fair rebuilds them closer, the holes are filled by that fair
  // instead of W (FillResult::choice).  Measured on 24 fills of 8 holes
  // cut into six shared meshes (docs/restoration.md): 10 came closer to the
  // truth (every camel-head, three double tori, three bunnies), none went
  // farther, and 13 are closer than CGAL's fair against 5 without (14 with
  // the second test, cut_hole_patches); the sphere cap keeps W.  The shark
  // takes 0.037 s against 0.024 s without (CGAL 0.016 s).
  bool choose_by_patches = true;
  // Two patches, and the Willmore patch from one solve along the normals
  // (rounds 1; three rounds make the same 24 choices): a quarter of the
  // cost of restore's set on four patches (the shark 0.037 s against
  // 0.168 s), which chose differently on 5 of the 24 and came closer than
  // CGAL on 11 instead of 13.
  RestorationOptions choice_options;
  // Where W rebuilds the known patches closer, a second test: this many
  // known patches of the same size are cut out and filled as the holes are
  // (their triangles Liepa's, not the mesh's), by W and by the cotan fair,
  // and the fair is taken where it fills them closer (FillResult::
  // cut_hole_choice); 0: the first test alone.  W is kept only where it
  // wins both.  Each test alone errs toward W where the other does not: on
  // a regular grid W rebuilds the mesh's own triangles almost exactly (the
  // torus's known patches to 8.5e-5 h against the fair's 5.5e-3 h), while
  // the cut holes, four patches whose errors spread more than the two
  // candidates differ, keep W on most camel-head and bunny fills.  Measured
  // on the 24 cut fills (docs/restoration.md): 6 came closer to the truth
  // (every torus, a double torus, an elephant), none went farther, and 14
  // are closer than CGAL's fair against 13; the fair forced everywhere
  // would be closer on 19 of the 24, W on spot's four and one elephant.
  // On single holes of 2 rings (around every 97th to 127th vertex) the
  // torus came 2.1 times closer (27 of 31 closer, 3 farther), the double
  // torus 4% and the elephant 3% closer, and spot 10% farther (5 of 30
  // farther, 1 closer).  Measured against the exact torus rather than the
  // mesh's chords, single holes in tori of R/r = 2.5 (a 32 x 80 grid) and 4 (48
  // x 80) come 21% and 33% closer on average, but 30 of 70 and 25 of 104
  // farther (the one around vertex 0 of the first, twice as far). The test runs
  // only where the first kept W, so the shark (the fair by the first) costs no
  // more; the sphere cap costs twice as much (0.067 s against 0.034 s).
  int cut_hole_patches = 4;
  // Fill by the cotan fair, with no choice (the cut holes' own fills).
  bool force_cotan_fair = false;
  // Once W or the fair is chosen, the density of the patches: four known
  // holes cut nearby (the second test's, where it ran) are filled as the
  // holes will be at refinement.density and at this denser one, and the
  // holes are refined at the denser one where its fills come closer than
  // denser_margin times the other's (the mean distance of the added
  // triangles' corners and centroids, which counts the sag of the chords;
  // 0: no test).  Liepa's sqrt 2 leaves a patch coarser than its
  // surroundings (a triangle stops splitting at 1.22 times the local
  // edge), farther from a smooth truth; but sqrt 3 everywhere was farther
  // on spot and the scans.  Measured (docs/restoration.md) on 144 fills of
  // 8 holes cut into six shared meshes (tools/cut_fill_sweep.sh, seeds
  // 1-26 less 12 and 19; the margin chosen on seeds 1-17): 51 came closer,
  // every torus by 18-38% and 23 of the 24 double tori by 9-33%, and 11
  // farther by 1-25% (spot, the elephant, the bunny); 122 are closer than
  // CGAL against 96, and on the 48 of seeds 18-26 42 against 34.  The
  // sphere cap comes to 7.1e-5 of the diagonal from 1.06e-4 (117 times
  // closer than CGAL).
  double denser_density = std::sqrt(3.0);
  double denser_margin = 0.93;
  // Where the first test chose the fair (no second test ran), the density
  // test runs only where the largest patch has at most this many new
  // vertices.  A cost bound: the test fills four known holes of that size
  // twice, and the shark's patches of 264 new vertices then doubled its
  // fill (4.6 times CGAL's time), while the cut holes of the double tori
  // (14-15 new vertices) came 9-33% closer.  (The scans' cut holes, camel-
  // head's 127 and the bunny's 102, would not have been refined densely.)
  int denser_fair_patch_size = 64;
  EnergyOptions energy;
  SolverOptions solver;
  StoppingRules rules;
};

struct FillResult {
  TriangleMesh mesh;
  std::vector<HolePatch> patches;
  std::vector<char> new_vertex;  // per vertex of `mesh`
  // Each input vertex's index in `mesh`: the same, less the copies welded
  // away before it (HolePatch::welded); a welded copy's is the kept
  // vertex's.
  std::vector<int> output_index;
  SolveSummary fairing;
  // The fairing over free positions thinned a triangle below the floor
  // (FillOptions::relax_rounds): its patches were relaxed tangentially, or
  // faired along the normals instead.
  bool relaxed_tangentially = false;
  bool fell_back_along_normals = false;
  // FillOptions::choose_by_patches: the known patches' figures, chosen
  // naming the candidate used (the best Willmore one, or the cotan fair
  // where it beat them all; the uniform fair is not taken, since its
  // figures on the mesh's own triangles say little of new ones), -1 when
  // the choice was off or no patch fitted; and whether the fair replaced W.
  RestorationChoice choice;
  // FillOptions::cut_hole_patches: the cut holes' figures, candidate 0 W
  // and 1 the cotan fair (num_patches 0 where the test did not run).
  RestorationChoice cut_hole_choice;
  // FillOptions::denser_density: the known holes' figures, candidate 0 at
  // refinement.density and 1 at denser_density (num_patches 0 where the
  // test did not run), and whether the holes were refined at the denser.
  RestorationChoice density_choice;
  bool refined_denser = false;
  bool filled_by_fair = false;
  double triangulation_seconds = 0;  // triangulation and refinement
};

// The loop that is plainly the outer border of an open surface (an open
// scan, a disk) rather than a hole in it, or -1: the longest loop, when it
// holds more boundary edges than all the other loops together and the area
// it spans (the norm of its vector area, (1/2) |sum p_i x p_{i+1}|) is at
// least `area_fraction` of the surface's area.  A hole in a closed surface
// spans a small part of it (the sphere cap z > 0.6 of data/sphere-hole.off
// 0.20); a border spans about all of it (a disk 1, a hemisphere 0.5).
int FindOuterBorder(const TriangleMesh& mesh, const MeshTopology& topology,
                    double area_fraction = 0.4,
                    double* spanned_fraction = nullptr);

// Fills the listed loops of `mesh` (whose topology is `topology`).  Throws
// std::runtime_error for a hole that cannot be triangulated.
FillResult FillHoles(const TriangleMesh& mesh, const MeshTopology& topology,
                     const std::vector<int>& loops, const FillOptions& options);

// G1 check of a filled hole: for each edge of the hole's loop, the dihedral
// angle across it (mesh triangle against patch triangle) minus the mean
// dihedral angle of the surrounding surface's edges at its two ends (the
// loop's own edges excluded); returns the largest absolute difference, in
// radians.  `original` is the topology before filling, `filled` the
// topology of `mesh` after, `output_index` FillResult's (empty: the input's
// vertices kept their indices).
double LargestDihedralJump(const MeshTopology& original, int loop,
                           const TriangleMesh& mesh, const MeshTopology& filled,
                           const std::vector<int>& output_index = {});

}  // namespace willmore

#endif  // WILLMORE_FILL_HOLES_H_
