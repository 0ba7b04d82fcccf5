// Restoration of a damaged region: a Willmore patch over the free vertices
// whose triangles stay sound.
//
// 1. The free vertices start from the uniform bi-Laplacian fair of the
//    region (classical_smoothing.h): a smooth surface that joins the held
//    surroundings, whatever the damage was.
// 2. `rounds` times: W is minimised with every free vertex moving along the
//    line through it in the direction of its area-weighted normal (LBFGS
//    over one offset a vertex; a backward-Euler step of infinite time in
//    willmore/denoise.h), and the normals are recomputed.
//
// Why, measured by tools/restoration_benchmark --cases=patches (noisy and
// scarred patches of camel-head, spot, the elephant and the bunny): W sees
// circles, not lengths, so minimised over free positions it slides
// vertices until an edge vanishes (EDGE_COLLAPSE after 58-172 iterations,
// smallest angles 0.01-1.9 degrees against 6-29 in the input); along the
// normals the triangles keep the bi-Laplacian start's shape (smallest
// angles 6-22 degrees) and every solve converges.
#ifndef WILLMORE_RESTORATION_H_
#define WILLMORE_RESTORATION_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/mesh.h"
#include "willmore/solve_summary.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct RestorationOptions {
  bool bilaplacian_start = true;
  int rounds = 3;
  // LBFGS iterations per round, and its relative tolerance on W.
  int max_iterations = 100;
  double function_tolerance = 1e-8;
};

// True when `options` can be used; otherwise false with the reason.
bool ValidateRestorationOptions(const RestorationOptions& options,
                                std::string* why);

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
