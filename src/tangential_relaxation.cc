#include "willmore/tangential_relaxation.h"

#include "willmore/mesh_measures.h"
#include "willmore/solve_region.h"
#include "willmore/topology.h"

namespace willmore {

void RelaxTangentially(const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed, int iterations,
                       double step, Eigen::Matrix3Xd* positions) {
  const int n = static_cast<int>(positions->cols());
  const std::vector<std::vector<int>> neighbours =
      VertexNeighbours(triangles, n);
  Eigen::Matrix3Xd next = *positions;
  for (int round = 0; round < iterations; ++round) {
    const Eigen::Matrix3Xd normals = VertexNormals(*positions, triangles);
    for (int v = 0; v < n; ++v) {
      if (fixed[v] || neighbours[v].empty()) continue;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int w : neighbours[v]) centroid += positions->col(w);
      centroid /= static_cast<double>(neighbours[v].size());
      Eigen::Vector3d offset = centroid - positions->col(v);
      const Eigen::Vector3d normal = normals.col(v);
      offset -= offset.dot(normal) * normal;
      next.col(v) = positions->col(v) + step * offset;
    }
    *positions = next;
  }
}

SolveSummary MinimizeRelaxingOnCollapse(const TriangleMesh& mesh,
                                        const WillmoreEnergy& energy,
                                        const EnergyOptions& energy_options,
                                        const std::vector<char>& fixed,
                                        const SolverOptions& options,
                                        const StoppingRules& rules, int rounds,
                                        Eigen::Matrix3Xd* positions) {
  SolveSummary total;
  total.initial_W = energy.Evaluate(*positions);
  for (int round = 0;; ++round) {
    // MinimizeOverFreeRegion reads the mesh's triangles, the solve's
    // positions from `positions`.
    const SolveSummary solve =
        MinimizeOverFreeRegion(mesh, energy, energy_options, fixed, options,
                               NextStageRules(rules, total), positions);
    AppendStage(solve, &total);
    if (solve.termination != Termination::kEdgeCollapse || round == rounds)
      break;
    RelaxTangentially(mesh.triangles, fixed, /*iterations=*/5, /*step=*/0.5,
                      positions);
  }
  total.final_W = energy.Evaluate(*positions);
  return total;
}

}  // namespace willmore
