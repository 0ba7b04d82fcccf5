#include "test_util.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "willmore/shapes.h"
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

TriangleMesh SphereWithBowtieHole(int levels, double lobe_radius, int* kept,
                                  int* copy) {
  const TriangleMesh sphere = Icosphere(levels);
  // p: the first vertex of valence six (the icosahedron's own twelve have
  // five), and its fan in order around it.
  std::vector<std::vector<int>> faces_at(sphere.num_vertices());
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    for (int s = 0; s < 3; ++s) faces_at[sphere.triangles(s, t)].push_back(t);
  }
  int p = 0;
  while (faces_at[p].size() != 6) ++p;
  std::vector<int> fan = {faces_at[p][0]};
  auto next_vertex = [&](int t) {  // the corner after p in triangle t
    for (int s = 0; s < 3; ++s) {
      if (sphere.triangles(s, t) == p) return sphere.triangles((s + 1) % 3, t);
    }
    return -1;
  };
  auto previous_vertex = [&](int t) {
    for (int s = 0; s < 3; ++s) {
      if (sphere.triangles(s, t) == p) return sphere.triangles((s + 2) % 3, t);
    }
    return -1;
  };
  while (fan.size() < 6) {
    for (int t : faces_at[p]) {
      if (previous_vertex(t) == next_vertex(fan.back())) {
        fan.push_back(t);
        break;
      }
    }
  }
  auto centroid = [&](int t) -> Eigen::Vector3d {
    return (sphere.positions.col(sphere.triangles(0, t)) +
            sphere.positions.col(sphere.triangles(1, t)) +
            sphere.positions.col(sphere.triangles(2, t))) /
           3;
  };
  // Each lobe: the triangles whose centroid lies within lobe_radius of a
  // centre beyond fan[0] (fan[3]) from p, far enough out that the fan's
  // neighbouring triangles stay.
  const Eigen::Vector3d at_p = sphere.positions.col(p);
  std::vector<char> remove(sphere.num_triangles(), 0);
  for (int side : {0, 3}) {
    const Eigen::Vector3d out = centroid(fan[side]) - at_p;
    const Eigen::Vector3d centre =
        at_p + (lobe_radius + 0.5 * out.norm()) * out.normalized();
    for (int t = 0; t < sphere.num_triangles(); ++t)
      remove[t] |= (centroid(t) - centre).norm() < lobe_radius;
  }
  // p's second wedge, fan[4] and fan[5], gets a copy of p.
  TriangleMesh split = sphere;
  split.positions.conservativeResize(3, sphere.num_vertices() + 1);
  split.positions.col(sphere.num_vertices()) = at_p;
  for (int t : {fan[4], fan[5]}) {
    for (int s = 0; s < 3; ++s) {
      if (split.triangles(s, t) == p)
        split.triangles(s, t) = sphere.num_vertices();
    }
  }
  TriangleMesh cut = RemoveTriangles(split, remove);
  *kept = *copy = -1;
  for (int v = 0; v < cut.num_vertices(); ++v) {
    if (cut.positions.col(v) != at_p) continue;
    (*kept < 0 ? *kept : *copy) = v;
  }
  return cut;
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
