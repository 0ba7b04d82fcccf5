// Which vertices a solver may move.
//
// A G1 (position and tangent) boundary condition holds the boundary loops
// and the `rings` rings of vertices next to them fixed: the fixed ring
// next to a loop fixes the tangent planes there.  A free boundary and a
// closed mesh hold nothing.
#ifndef WILLMORE_VERTEX_CONSTRAINTS_H_
#define WILLMORE_VERTEX_CONSTRAINTS_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {

// 1 for each vertex within `rings` rings of a loop that is not free
// (loop_is_free may be empty: then no loop is free), 0 otherwise.
std::vector<char> FixedBoundaryVertices(
    const MeshTopology& topology, int rings,
    const std::vector<bool>& loop_is_free = {});

// The fixed set for an energy's boundary convention: G1 with `rings` rings
// around every fixed loop, nothing for free loops and closed meshes.
std::vector<char> FixedVerticesFor(const MeshTopology& topology,
                                   const EnergyOptions& options, int rings);

// The free vertices (fixed[v] == 0) whose part of the free region (free
// vertices joined by edges) has no held vertex next to it.  A restoration
// rebuilds the region from the surface around it: the bi-Laplacian fair of
// such a part is singular (any affine map of it solves L L x = 0), and
// solving it puts every vertex at the origin.
int FreeVerticesWithoutHeldSurroundings(const Eigen::Matrix3Xi& triangles,
                                        const std::vector<char>& fixed);

}  // namespace willmore

#endif  // WILLMORE_VERTEX_CONSTRAINTS_H_
