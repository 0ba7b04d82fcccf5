#include "willmore/fill_holes.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "willmore/mesh_measures.h"
#include "willmore/restoration.h"
#include "willmore/solve_region.h"

namespace willmore {

FillResult FillHoles(const TriangleMesh& mesh, const MeshTopology& topology,
                     const std::vector<int>& loops,
                     const FillOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FillResult result;
  result.mesh = mesh;
  result.patches = TriangulateHoles(topology, loops, &result.mesh);
  if (options.refine) {
    RefineHolePatches(topology, options.refinement, &result.patches,
                      &result.mesh);
  }
  result.triangulation_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  const MeshTopology filled = BuildTopology(result.mesh);
  result.new_vertex.assign(result.mesh.num_vertices(), 0);
  for (const HolePatch& patch : result.patches) {
    for (int v : patch.new_vertices) result.new_vertex[v] = 1;
  }
  InitialFairing(filled, result.new_vertex, &result.mesh);
  const WillmoreEnergy energy(filled, options.energy);
  const bool any_new =
      std::count(result.new_vertex.begin(), result.new_vertex.end(), 1) > 0;
  if (options.fair && any_new) {
    std::vector<char> fixed(result.new_vertex.size());
    for (size_t v = 0; v < fixed.size(); ++v) fixed[v] = !result.new_vertex[v];
    // Only the patches and the rings around them enter the solve: the
    // fairing's cost follows the holes, not the mesh (solve_region.h).
    if (options.along_normals) {
      RestorationOptions along;
      along.bilaplacian_start = false;  // InitialFairing gave it
      result.fairing =
          RestoreAlongNormals(result.mesh, energy, options.energy, fixed, along,
                              options.rules, &result.mesh.positions);
    } else {
      result.fairing = MinimizeOverFreeRegion(
          result.mesh, energy, options.energy, fixed, options.solver,
          options.rules, &result.mesh.positions);
    }
  } else {
    result.fairing.termination = Termination::kConvergence;
    result.fairing.message =
        options.fair ? "no new vertex to fair" : "fairing switched off";
    result.fairing.initial_W = result.fairing.final_W =
        energy.Evaluate(result.mesh.positions);
  }
  result.fairing.total_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

int FindOuterBorder(const TriangleMesh& mesh, const MeshTopology& topology,
                    double area_fraction, double* spanned_fraction) {
  if (spanned_fraction) *spanned_fraction = 0;
  const int num_loops = topology.num_boundary_loops();
  if (num_loops == 0) return -1;
  int longest = 0;
  size_t total = 0;
  for (int l = 0; l < num_loops; ++l) {
    total += topology.boundary_loops[l].size();
    if (topology.boundary_loops[l].size() >
        topology.boundary_loops[longest].size()) {
      longest = l;
    }
  }
  const std::vector<int>& loop = topology.boundary_loops[longest];
  if (2 * loop.size() <= total) return -1;
  Eigen::Vector3d vector_area = Eigen::Vector3d::Zero();
  for (size_t s = 0; s < loop.size(); ++s) {
    vector_area += mesh.positions.col(loop[s]).cross(
        mesh.positions.col(loop[(s + 1) % loop.size()]));
  }
  const double area = SurfaceArea(mesh.positions, mesh.triangles);
  const double fraction = area > 0 ? 0.5 * vector_area.norm() / area : 0;
  if (spanned_fraction) *spanned_fraction = fraction;
  return fraction >= area_fraction ? longest : -1;
}

double LargestDihedralJump(const MeshTopology& original, int loop,
                           const TriangleMesh& mesh,
                           const MeshTopology& filled) {
  const std::vector<int>& vertices = original.boundary_loops[loop];
  const int n = static_cast<int>(vertices.size());
  std::vector<int> position_in_loop(filled.num_vertices, -1);
  for (int s = 0; s < n; ++s) position_in_loop[vertices[s]] = s;
  auto is_loop_edge = [&](int a, int b) {
    const int s = position_in_loop[a], t = position_in_loop[b];
    return s >= 0 && t >= 0 && (t == (s + 1) % n || s == (t + 1) % n);
  };
  // The dihedral angle of every edge of the filled mesh at a loop vertex,
  // split into loop edges and the others of the original surface.
  std::vector<double> around_sum(n, 0.0);
  std::vector<int> around_count(n, 0);
  std::vector<std::pair<std::array<int, 2>, double>> border;
  const Eigen::Matrix3Xd& x = mesh.positions;
  for (const Diamond& d : filled.diamonds) {
    const int i = d.i(), j = d.j();
    if (position_in_loop[i] < 0 && position_in_loop[j] < 0) continue;
    const double angle =
        DihedralAngle(x.col(i), x.col(j), x.col(d.l()), x.col(d.k()));
    if (is_loop_edge(i, j)) {
      border.push_back({{i, j}, angle});
      continue;
    }
    // Edges into the patch are not "the surface around it".
    const int other_end = position_in_loop[i] >= 0 ? j : i;
    if (other_end >= original.num_vertices) continue;
    bool original_edge = false;
    const int v = position_in_loop[i] >= 0 ? i : j;
    for (int r = original.ring_offsets[v]; r < original.ring_offsets[v + 1];
         ++r) {
      original_edge |= original.ring_neighbors[r] == other_end;
    }
    if (!original_edge) continue;
    for (int end : {i, j}) {
      if (position_in_loop[end] >= 0) {
        around_sum[position_in_loop[end]] += angle;
        ++around_count[position_in_loop[end]];
      }
    }
  }
  double largest = 0;
  for (const auto& [edge, angle] : border) {
    double sum = 0;
    int count = 0;
    for (int end : edge) {
      sum += around_sum[position_in_loop[end]];
      count += around_count[position_in_loop[end]];
    }
    if (count == 0) continue;
    largest = std::max(largest, std::abs(angle - sum / count));
  }
  return largest;
}

}  // namespace willmore
