// Restoration of a damaged region: a Willmore patch over the free vertices
// whose triangles stay sound.
//
// 1. The free vertices start from the cotangent bi-Laplacian fair of the
//    region (classical_smoothing.h, CGAL's `fair`): a smooth surface that
//    joins the held surroundings.
// 2. Willmore flow from there for the time (scale h)^2 (h the median edge
//    length), in `rounds` backward-Euler steps with every free vertex moving
//    along the line through it in the direction of its area-weighted normal
//    (LBFGS over one offset a vertex, willmore/denoise.h), the normals
//    recomputed between steps.  An infinite scale, the default, minimises
//    W along the normals: the region's Willmore patch.
//
// Why, measured by tools/restoration_benchmark --cases=patches (noisy and
// scarred patches of camel-head, spot, the elephant and the bunny): W sees
// circles, not lengths, so minimised over free positions it slides
// vertices until an edge vanishes (EDGE_COLLAPSE after 58-172 iterations,
// smallest angles 0.01-1.9 degrees against 6-29 in the input); along the
// normals the triangles keep the bi-Laplacian start's shape (smallest
// angles 6-22 degrees) and every solve converges.  From the cotangent fair
// the Willmore patch is closer to the truth than that fair in 6 of the
// benchmark's 12 cases (the bunny's 0.42 h against 0.67 h) and ties in one;
// from the uniform fair it was in 4.  It is farther on camel-head and the
// noisy elephant.  A finite flow from the fair, (3 h)^2, is closer in 8, but
// leaves a large region near its fair: a bumped cap of a sphere (a Willmore
// surface) stays 0.46 h off it, where the Willmore patch comes within
// 0.02 h (docs/restoration.md).
#ifndef WILLMORE_RESTORATION_H_
#define WILLMORE_RESTORATION_H_

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "willmore/classical_smoothing.h"
#include "willmore/mesh.h"
#include "willmore/solve_summary.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct RestorationOptions {
  bool bilaplacian_start = true;
  LaplacianWeights start_weights = LaplacianWeights::kCotangent;
  // The flow's time is (scale h)^2; infinity: W minimised along the normals.
  double scale = std::numeric_limits<double>::infinity();
  int rounds = 3;
  // LBFGS iterations per round, and its relative tolerance on W.
  int max_iterations = 100;
  double function_tolerance = 1e-8;
};

// True when `options` can be used; otherwise false with the reason.
bool ValidateRestorationOptions(const RestorationOptions& options,
                                std::string* why);

// Throws OptionsError when a part of the free region (fixed[v] == 0) has
// no held vertex around it (FreeVerticesWithoutHeldSurroundings): the
// restoration's bi-Laplacian start is singular there.
void CheckRestorationSelection(const Eigen::Matrix3Xi& triangles,
                               const std::vector<char>& fixed);

// Restores the free vertices (fixed[v] == 0) of `mesh` at `positions`, over
// their solve region when that is exact (solve_region.h).  W in the
// summary is the whole mesh's.
SolveSummary RestoreAlongNormals(const TriangleMesh& mesh,
                                 const WillmoreEnergy& energy,
                                 const EnergyOptions& energy_options,
                                 const std::vector<char>& fixed,
                                 const RestorationOptions& options,
                                 const StoppingRules& rules,
                                 Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_RESTORATION_H_
