#include "test_util.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "willmore/topology.h"

namespace willmore {
namespace testing {

Eigen::VectorXd CentralDifferences(
    const std::function<double(const Eigen::VectorXd&)>& f,
    const Eigen::VectorXd& x, double h) {
  Eigen::VectorXd gradient(x.size());
  Eigen::VectorXd probe = x;
  for (int i = 0; i < x.size(); ++i) {
    probe[i] = x[i] + h;
    const double plus = f(probe);
    probe[i] = x[i] - h;
    const double minus = f(probe);
    probe[i] = x[i];
    gradient[i] = (plus - minus) / (2 * h);
  }
  return gradient;
}

TriangleMesh CloseLoopsWithVertex(const TriangleMesh& mesh,
                                  const Eigen::Vector3d& apex) {
  const MeshTopology topology = BuildTopology(mesh);
  TriangleMesh closed = mesh;
  const int n = mesh.num_vertices();
  const int loops = topology.num_boundary_loops();
  closed.positions.conservativeResize(3, n + loops);
  std::vector<Eigen::Vector3i> faces;
  for (const BoundaryEdge& e : topology.boundary_edges) {
    const int cone = n + topology.loop_of_vertex[e.from];
    // The new face runs through the boundary edge the other way.
    faces.emplace_back(e.to, e.from, cone);
  }
  for (int l = 0; l < loops; ++l) closed.positions.col(n + l) = apex;
  const int m = mesh.num_triangles();
  closed.triangles.conservativeResize(3, m + faces.size());
  for (size_t f = 0; f < faces.size(); ++f)
    closed.triangles.col(m + f) = faces[f];
  return closed;
}

int LoopWithEdges(const MeshTopology& topology, int edges) {
  for (int l = 0; l < topology.num_boundary_loops(); ++l) {
    if (static_cast<int>(topology.boundary_loops[l].size()) == edges) return l;
  }
  return -1;
}

std::string MakeTemporaryFolder() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern =
      std::string(base ? base : "/tmp") + "/willmore_test_XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr)
    throw std::runtime_error("mkdtemp failed");
  return buffer.data();
}

void WriteText(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

}  // namespace testing
}  // namespace willmore
