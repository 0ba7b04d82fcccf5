// The part of a mesh that a solve over its free vertices touches, so that
// restoring or filling a small region costs what the region costs, not
// what the whole mesh costs.
//
// Every energy term whose gradient reaches a free vertex v is a diamond of
// an edge (i, j) with v among its four vertices, so i and j lie within one
// ring of v.  The region is every triangle at a vertex within one ring of a
// free vertex: it holds each such diamond whole, and the full fan of each
// of its edge endpoints, so an endpoint is interior in the region exactly
// when it is interior in the mesh and every term keeps its weight (the
// number of counted endpoints).  Under the fixed boundary convention (or on
// a closed mesh) the region's energy therefore differs from the mesh's by a
// constant, with the same gradient at every free vertex.  Vertices at the
// region's margin whose triangles there fall into separate fans are split
// into copies, so that the region is a manifold; they are all held.
#ifndef WILLMORE_SOLVE_REGION_H_
#define WILLMORE_SOLVE_REGION_H_

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "willmore/mesh.h"
#include "willmore/minimizer.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct SolveRegion {
  TriangleMesh mesh;
  // The mesh vertex of each region vertex (copies share one).
  std::vector<int> mesh_vertex;
  // Held vertices, in the region's numbering.
  std::vector<char> fixed;
};

// The region of the mesh with these positions and triangles.
SolveRegion ExtractSolveRegion(const Eigen::Matrix3Xd& positions,
                               const Eigen::Matrix3Xi& triangles,
                               const std::vector<char>& fixed);

// The options of a region's energy: `energy_options` under the fixed
// boundary convention, which makes it differ from the mesh's by a constant.
EnergyOptions RegionEnergyOptions(const EnergyOptions& energy_options);

// A solve over the free vertices: given an energy, its mesh's triangles, the
// held vertices, the stopping rules and the positions to change.
using FreeVertexSolve = std::function<SolveSummary(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xi& triangles,
    const std::vector<char>& fixed, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions)>;

// Runs `solve` on the region of the free vertices of `mesh` at
// `positions` when that is exact and smaller than `max_fraction` of the
// mesh's vertices (see MinimizeOverFreeRegion), else on the whole mesh.
SolveSummary SolveOverFreeRegion(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const StoppingRules& rules, const FreeVertexSolve& solve,
    Eigen::Matrix3Xd* positions, bool* restricted = nullptr,
    double max_fraction = 0.5);

// Minimize (minimizer.h) over the free vertices of `mesh` at `positions`,
// on the region alone when that is exact and smaller than `max_fraction`
// of the mesh's vertices: under the fixed boundary convention or on a
// closed mesh with something held (free loops close at infinity through
// the whole loop).  W in the summary and the trace is the whole mesh's
// (the region's plus the constant the rest contributes), and rules.target_W
// refers to it.  *restricted (if given) says whether the region was used.
SolveSummary MinimizeOverFreeRegion(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions, bool* restricted = nullptr,
    double max_fraction = 0.5);

}  // namespace willmore

#endif  // WILLMORE_SOLVE_REGION_H_
