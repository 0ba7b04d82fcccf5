#include "energy_report.h"

#include "willmore/mesh_measures.h"

namespace willmore {
namespace cli {

void WriteEnergyKeys(const std::string& input, const TriangleMesh& mesh,
                     const MeshTopology& topology, const WillmoreEnergy& energy,
                     JsonWriter* json) {
  const EnergyStatistics statistics = energy.Statistics(mesh.positions);
  json->Key("input").String(input);
  json->Key("vertices").Integer(mesh.num_vertices());
  json->Key("faces").Integer(mesh.num_triangles());
  json->Key("interior_edges").Integer(topology.num_interior_edges());
  json->Key("boundary_edges").Integer(topology.num_boundary_edges());
  json->Key("boundary_loops").Integer(topology.num_boundary_loops());
  json->Key("boundary").String(BoundaryModeName(energy.boundary()));
  json->Key("W").Number(statistics.W);
  json->Key("W_bobenko").Number(statistics.W / 2);
  json->Key("min_beta").Number(statistics.min_beta);
  json->Key("cocircular_edges").Integer(statistics.cocircular_edges);
  const EdgeLengthSummary edges =
      SummarizeEdgeLengths(mesh.positions, mesh.triangles);
  json->Key("shortest_edge").Number(edges.shortest);
  json->Key("median_edge").Number(edges.median);
}

}  // namespace cli
}  // namespace willmore
