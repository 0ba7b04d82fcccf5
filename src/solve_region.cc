#include "willmore/solve_region.h"

#include <algorithm>
#include <array>
#include <numeric>

#include "willmore/topology.h"

namespace willmore {
namespace {

int Find(std::vector<int>* parent, int a) {
  while ((*parent)[a] != a) {
    (*parent)[a] = (*parent)[(*parent)[a]];
    a = (*parent)[a];
  }
  return a;
}

}  // namespace

SolveRegion ExtractSolveRegion(const Eigen::Matrix3Xd& positions,
                               const Eigen::Matrix3Xi& triangles,
                               const std::vector<char>& fixed) {
  const int n = static_cast<int>(positions.cols());
  const Eigen::Matrix3Xi& t = triangles;
  // Vertices within one ring of a free vertex.
  std::vector<char> near(n, 0);
  for (int f = 0; f < t.cols(); ++f) {
    if (!fixed[t(0, f)] || !fixed[t(1, f)] || !fixed[t(2, f)]) {
      for (int c = 0; c < 3; ++c) near[t(c, f)] = 1;
    }
  }
  std::vector<int> faces;
  for (int f = 0; f < t.cols(); ++f) {
    if (near[t(0, f)] || near[t(1, f)] || near[t(2, f)]) faces.push_back(f);
  }
  // One node per (face, corner); corners of one vertex in two faces that
  // share an edge at it belong to one fan.
  const int m = static_cast<int>(faces.size());
  std::vector<int> parent(3 * m);
  std::iota(parent.begin(), parent.end(), 0);
  // Halfedges (a, b) of the region's faces, keyed to find the twin.
  std::vector<std::array<int, 3>> halfedges;  // a, b, node of a's corner
  halfedges.reserve(3 * m);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < 3; ++c) {
      halfedges.push_back(
          {t(c, faces[r]), t((c + 1) % 3, faces[r]), 3 * r + c});
    }
  }
  // The twin of (a, b) is (b, a): the corner at a of this face and the
  // corner at a of the twin's face (the twin's end) are one fan, and so are
  // the corners at b.
  std::vector<std::array<int, 3>> sorted = halfedges;
  std::sort(sorted.begin(), sorted.end());
  auto node_at = [&](int face_index, int vertex) {
    for (int c = 0; c < 3; ++c) {
      if (t(c, faces[face_index]) == vertex) return 3 * face_index + c;
    }
    return -1;
  };
  for (const auto& [a, b, node] : halfedges) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(),
                                     std::array<int, 3>{b, a, -1});
    if (it == sorted.end() || (*it)[0] != b || (*it)[1] != a) continue;
    const int here = node / 3, there = (*it)[2] / 3;
    const int unite[2][2] = {{node_at(here, a), node_at(there, a)},
                             {node_at(here, b), node_at(there, b)}};
    for (const auto& pair : unite) {
      const int p = Find(&parent, pair[0]), q = Find(&parent, pair[1]);
      if (p != q) parent[p] = q;
    }
  }
  SolveRegion region;
  std::vector<int> index(3 * m, -1);
  region.mesh.triangles.resize(3, m);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int root = Find(&parent, 3 * r + c);
      if (index[root] < 0) {
        index[root] = static_cast<int>(region.mesh_vertex.size());
        region.mesh_vertex.push_back(t(c, faces[r]));
      }
      region.mesh.triangles(c, r) = index[root];
    }
  }
  const int k = static_cast<int>(region.mesh_vertex.size());
  region.mesh.positions.resize(3, k);
  region.fixed.resize(k);
  // A vertex split into copies is never free: free vertices and their
  // neighbours keep their whole fan.
  std::vector<int> copies(n, 0);
  for (int v : region.mesh_vertex) ++copies[v];
  for (int s = 0; s < k; ++s) {
    const int v = region.mesh_vertex[s];
    region.mesh.positions.col(s) = positions.col(v);
    region.fixed[s] = fixed[v] || copies[v] > 1;
  }
  return region;
}

EnergyOptions RegionEnergyOptions(const EnergyOptions& energy_options) {
  EnergyOptions region_options = energy_options;
  region_options.boundary = BoundaryMode::kFixed;
  region_options.free_loops.clear();
  return region_options;
}

SolveSummary SolveOverFreeRegion(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const StoppingRules& rules, const FreeVertexSolve& solve,
    Eigen::Matrix3Xd* positions, bool* restricted, double max_fraction) {
  if (restricted) *restricted = false;
  const bool any_free_loop =
      energy.boundary() == BoundaryMode::kFree ||
      std::count(energy_options.free_loops.begin(),
                 energy_options.free_loops.end(), true) > 0;
  const bool any_fixed = std::count(fixed.begin(), fixed.end(), 1) > 0;
  if (any_free_loop || !any_fixed) {
    return solve(energy, mesh.triangles, fixed, rules, positions);
  }
  SolveRegion region = ExtractSolveRegion(*positions, mesh.triangles, fixed);
  if (region.mesh.num_vertices() > max_fraction * mesh.num_vertices()) {
    return solve(energy, mesh.triangles, fixed, rules, positions);
  }
  if (restricted) *restricted = true;
  const MeshTopology topology = BuildTopology(region.mesh);
  const WillmoreEnergy region_energy(topology,
                                     RegionEnergyOptions(energy_options));
  // W of the rest, which the free vertices do not change.
  const double rest = energy.Evaluate(*positions) -
                      region_energy.Evaluate(region.mesh.positions);
  StoppingRules region_rules = rules;
  region_rules.target_W = rules.target_W - rest;
  // Progress reports the whole mesh's W, as the trace does.
  if (rules.on_progress) {
    region_rules.on_progress = [&rules, rest](const ProgressUpdate& update) {
      ProgressUpdate whole = update;
      whole.record.W += rest;
      rules.on_progress(whole);
    };
  }
  SolveSummary summary =
      solve(region_energy, region.mesh.triangles, region.fixed, region_rules,
            &region.mesh.positions);
  for (IterationRecord& record : summary.trace) record.W += rest;
  summary.initial_W += rest;
  summary.final_W += rest;
  for (int s = 0; s < region.mesh.num_vertices(); ++s) {
    if (!region.fixed[s])
      positions->col(region.mesh_vertex[s]) = region.mesh.positions.col(s);
  }
  return summary;
}

SolveSummary MinimizeOverFreeRegion(
    const TriangleMesh& mesh, const WillmoreEnergy& energy,
    const EnergyOptions& energy_options, const std::vector<char>& fixed,
    const SolverOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions, bool* restricted, double max_fraction) {
  return SolveOverFreeRegion(
      mesh, energy, energy_options, fixed, rules,
      [&options](const WillmoreEnergy& e, const Eigen::Matrix3Xi&,
                 const std::vector<char>& f, const StoppingRules& r,
                 Eigen::Matrix3Xd* x) { return Minimize(e, f, options, r, x); },
      positions, restricted, max_fraction);
}

}  // namespace willmore
