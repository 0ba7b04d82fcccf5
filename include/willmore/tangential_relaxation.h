// Tangential relaxation: sounder triangles for a minimisation that W would
// otherwise degenerate.
//
// W sees circles, not lengths, and lowers itself on many meshes by
// shrinking an edge to nothing; the collapse guard (StoppingRules::
// min_edge_ratio) stops the solve there.  Measured with `willmore minimize`
// on the defaults (preconditioned-lbfgs): bob_small stopped at W 43.8 with
// its smallest angle 0.11 degrees (6.6 in the input), the elephant at W 214.8
// with 0.16 degrees (30.0).  Relaxing the mesh within the surface (each free
// vertex moved toward its neighbours' centroid in its tangent plane, a few
// times) and going on lets the solver continue, but left to run it
// degenerates again (three rounds: bob_small 0.30 degrees, the elephant
// 0.43).  So after the first collapse every round stops where a triangle
// at a free vertex would fall below half the input's smallest angle
// (StoppingRules::min_angle), and the result is the lowest W reached above
// that floor: bob_small W_bobenko 23.6 with 3.9 degrees, the elephant 134.1
// with 15.2 (docs/usage.md).  A relaxation raises W (bob_small from 42.7 to
// 72.5: W sees the sampling), so it is never the last step.
#ifndef WILLMORE_TANGENTIAL_RELAXATION_H_
#define WILLMORE_TANGENTIAL_RELAXATION_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/mesh.h"
#include "willmore/solve_summary.h"
#include "willmore/solver_options.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// `iterations` rounds of moving every vertex not held (fixed[v] == 0) by
// `step` times the offset to its neighbours' centroid, less that offset's
// part along the vertex's area-weighted normal.  The surface moves only at
// second order in the edge length (its curvature); the triangles even out.
void RelaxTangentially(const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed, int iterations,
                       double step, Eigen::Matrix3Xd* positions);

// MinimizeOverFreeRegion (solve_region.h) under `rules`.  Where it ends at
// the collapse guard (EDGE_COLLAPSE), RelaxTangentially(5 rounds, step 0.5)
// and go on in rounds, at most `rounds` of them, sharing
// rules.max_iterations; each ends where a triangle at a free vertex would
// get an angle below half the input's smallest one there and is followed by
// a relaxation.  The rounds end when three in a row lowered W by less than
// 1e-3 of its decrease (CONVERGENCE), and the result is the lowest W
// reached above that angle, the input included.  The trace holds the
// solves in turn, numbered on (W rises where a relaxation came in between);
// initial_W and final_W are the first start's and the result's.
//
// With `redo_where_thinned` (minimize's), a first solve that ends without
// reaching the guard but with such a triangle below that angle, and with W
// above 1e-6 of the input's (at W's global minimum 0, a sphere's or a
// plane's, thin triangles are the surface's), is redone from the input in
// the rounds, with max_iterations of their own: W thins triangles without
// an edge reaching the guard too.  fill has remedies of its own
// (fill_holes.h) and leaves it off.
SolveSummary MinimizeRelaxingOnCollapse(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules, int rounds,
    Eigen::Matrix3Xd* positions, bool redo_where_thinned = false);

}  // namespace willmore

#endif  // WILLMORE_TANGENTIAL_RELAXATION_H_
