// Which vertices a restoration may move: the user's selections.
//
// Each returns one entry per mesh vertex, 1 for free.  Files use the
// 0-based vertex and face numbers of the mesh file (TriangleMesh::file_vertex
// and file_face map them), one number a line; blank lines and '#' comments
// are allowed.  Bad files throw InputError naming the file and line.
#ifndef WILLMORE_VERTEX_SELECTION_H_
#define WILLMORE_VERTEX_SELECTION_H_

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {

std::vector<char> FreeVerticesFromFile(const std::string& path,
                                       const TriangleMesh& mesh);

// The numbers of an index file's `contents`, each with its line; throws
// InputError naming `path` and the line of the first bad entry.
std::vector<std::pair<long long, int>> ParseIndexList(
    const std::string& path, const std::string& contents);

// All vertices of the listed faces (the paper's "blue triangles").
std::vector<char> FreeFaceVerticesFromFile(const std::string& path,
                                           const TriangleMesh& mesh);
std::vector<char> FreeVerticesInSphere(const TriangleMesh& mesh,
                                       const Eigen::Vector3d& centre,
                                       double radius);
// Vertices whose PLY property `name` is non-zero.
std::vector<char> FreeVerticesFromProperty(const TriangleMesh& mesh,
                                           const std::string& name);

}  // namespace willmore

#endif  // WILLMORE_VERTEX_SELECTION_H_
