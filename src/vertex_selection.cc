#include "willmore/vertex_selection.h"

#include <algorithm>
#include <unordered_map>

#include "text_lines.h"
#include "willmore/atomic_file.h"
#include "willmore/polygon_soup.h"

namespace willmore {
namespace {

std::vector<std::pair<long long, int>> ReadIndexFile(const std::string& path) {
  return ParseIndexList(path, ReadWholeFile(path));
}

}  // namespace

std::vector<std::pair<long long, int>> ParseIndexList(
    const std::string& path, const std::string& contents) {
  internal::LineReader lines(contents);
  std::string_view line;
  std::vector<std::pair<long long, int>> indices;
  while (lines.Next(&line)) {
    const std::vector<std::string_view> tokens = internal::Tokenize(line);
    if (tokens.empty()) continue;
    long long index;
    if (tokens.size() != 1 || !internal::ParseInteger(tokens[0], &index) ||
        index < 0) {
      throw InputError(path + ": line " + std::to_string(lines.line_number()) +
                       ": expected one non-negative index, found " +
                       internal::Quote(line));
    }
    indices.emplace_back(index, lines.line_number());
  }
  return indices;
}

namespace {

// File number -> mesh index (identity for meshes made in memory).
std::unordered_map<long long, std::vector<int>> Inverse(
    const std::vector<int>& file_index, int count) {
  std::unordered_map<long long, std::vector<int>> inverse;
  for (int i = 0; i < count; ++i) {
    inverse[file_index.empty() ? i : file_index[i]].push_back(i);
  }
  return inverse;
}

}  // namespace

std::vector<char> FreeVerticesFromFile(const std::string& path,
                                       const TriangleMesh& mesh) {
  const auto inverse = Inverse(mesh.file_vertex, mesh.num_vertices());
  const long long limit =
      mesh.file_vertex.empty()
          ? mesh.num_vertices()
          : 1LL + *std::max_element(mesh.file_vertex.begin(),
                                    mesh.file_vertex.end());
  std::vector<char> free(mesh.num_vertices(), 0);
  for (const auto& [index, line] : ReadIndexFile(path)) {
    const auto found = inverse.find(index);
    if (found == inverse.end()) {
      throw InputError(path + ": line " + std::to_string(line) + ": vertex " +
                       std::to_string(index) +
                       (index >= limit
                            ? " is out of range (the mesh has " +
                                  std::to_string(limit) + " vertices)"
                            : " is not used by any face"));
    }
    for (int v : found->second) free[v] = 1;
  }
  return free;
}

std::vector<char> FreeFaceVerticesFromFile(const std::string& path,
                                           const TriangleMesh& mesh) {
  const auto inverse = Inverse(mesh.file_face, mesh.num_triangles());
  std::vector<char> free(mesh.num_vertices(), 0);
  for (const auto& [index, line] : ReadIndexFile(path)) {
    const auto found = inverse.find(index);
    if (found == inverse.end()) {
      throw InputError(path + ": line " + std::to_string(line) + ": face " +
                       std::to_string(index) +
                       " is out of range or was not kept");
    }
    for (int f : found->second) {
      for (int c = 0; c < 3; ++c) free[mesh.triangles(c, f)] = 1;
    }
  }
  return free;
}

std::vector<char> FreeVerticesInSphere(const TriangleMesh& mesh,
                                       const Eigen::Vector3d& centre,
                                       double radius) {
  std::vector<char> free(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    free[v] = (mesh.positions.col(v) - centre).norm() <= radius;
  }
  return free;
}

std::vector<char> FreeVerticesFromProperty(const TriangleMesh& mesh,
                                           const std::string& name) {
  const auto found = mesh.vertex_properties.find(name);
  if (found == mesh.vertex_properties.end()) {
    std::string known;
    for (const auto& entry : mesh.vertex_properties) {
      known += (known.empty() ? "" : ", ") + entry.first;
    }
    throw InputError("the mesh has no vertex property '" + name +
                     "' (it has: " + (known.empty() ? "none" : known) + ")");
  }
  std::vector<char> free(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) free[v] = found->second[v] != 0;
  return free;
}

}  // namespace willmore
