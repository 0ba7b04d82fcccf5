// willmore energy: the energy report of one mesh.
#include <gflags/gflags.h>

#include <iostream>
#include <map>

#include "command_registry.h"
#include "common_flags.h"
#include "energy_report.h"
#include "json_writer.h"
#include "python_plots.h"
#include "solve_flags.h"
#include "willmore/mesh_io.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

WILLMORE_PATH_FLAG(
    per_vertex, "", kEnergyCommand,
    "Also write the mesh as PLY with W_v as the 'quality' vertex "
    "property and the discrete Gauss curvature as 'gauss_curvature'.");

namespace willmore {
namespace cli {

int RunEnergyCommand() {
  const EnergyOptions options = EnergyOptionsFromFlags();
  if (!FLAGS_per_vertex.empty()) {
    if (FileExtension(FLAGS_per_vertex) != "ply") {
      throw UsageError("--per_vertex=" + FLAGS_per_vertex +
                       " must name a .ply file");
    }
    CheckOutputPath("per_vertex", FLAGS_per_vertex);
  }
  if (!FLAGS_render.empty()) {
    if (FileExtension(FLAGS_render) != "png")
      throw UsageError("--render=" + FLAGS_render + " must end in .png");
    CheckOutputPath("render", FLAGS_render);
    CheckMatplotlib("--render");
  }
  MeshRepairReport repair;
  const TriangleMesh mesh = LoadInputMesh(&repair);
  const MeshTopology topology = BuildTopology(mesh);
  CheckFreeLoops(options, topology.num_boundary_loops());
  const WillmoreEnergy energy(topology, options);

  JsonWriter json;
  json.BeginObject();
  WriteEnergyKeys(FLAGS_input, mesh, topology, energy, &json);
  if (FLAGS_repair) json.Key("repair").String(repair.Summary());
  json.EndObject();

  if (!FLAGS_per_vertex.empty()) {
    std::map<std::string, Eigen::VectorXd> scalars;
    scalars["quality"] = energy.VertexEnergies(mesh.positions);
    scalars["gauss_curvature"] = GaussCurvature(mesh);
    WriteMesh(FLAGS_per_vertex, mesh, scalars);
  }
  if (!FLAGS_render.empty()) {
    const Eigen::VectorXd w = energy.VertexEnergies(mesh.positions);
    RenderMesh(mesh, std::vector<double>(w.data(), w.data() + w.size()),
               nullptr, nullptr,
               FLAGS_input +
                   ": W = " + std::to_string(energy.Evaluate(mesh.positions)),
               FLAGS_render);
  }
  std::cout << json.text() << std::endl;
  return 0;
}

}  // namespace cli
}  // namespace willmore
