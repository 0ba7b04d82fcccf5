// The `energy` keys every command reports for a mesh: a contract shared by
// `willmore energy` and the reports of later commands.
#ifndef WILLMORE_CLI_ENERGY_REPORT_H_
#define WILLMORE_CLI_ENERGY_REPORT_H_

#include <string>

#include "json_writer.h"
#include "willmore/mesh.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

namespace willmore {
namespace cli {

// Writes "input", "vertices", "faces", "interior_edges", "boundary_edges",
// "boundary_loops", "boundary", "W", "W_bobenko", "min_beta" and
// "cocircular_edges" into the open object of `json`.
void WriteEnergyKeys(const std::string& input, const TriangleMesh& mesh,
                     const MeshTopology& topology, const WillmoreEnergy& energy,
                     JsonWriter* json);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_ENERGY_REPORT_H_
