// The selection flags (--free_vertices, --free_faces, --free_sphere,
// --free_property) of restore, denoise and compare.
#ifndef WILLMORE_CLI_SELECTION_FLAGS_H_
#define WILLMORE_CLI_SELECTION_FLAGS_H_

#include <vector>

#include "willmore/mesh.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {
namespace cli {

// How many of the selection flags were given.
int NumSelectionFlagsGiven();
bool SelectionFlagGiven();
// Refuses more than one selection flag, or a malformed --free_sphere.
void CheckSelectionFlags();
// Everything outside the selection, or, without one, the G1 boundary set
// of the energy's convention (--fixed_rings).
std::vector<char> FixedVerticesFromFlags(const TriangleMesh& mesh,
                                         const MeshTopology& topology,
                                         const EnergyOptions& options);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_SELECTION_FLAGS_H_
