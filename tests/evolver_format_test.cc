// The Surface Evolver datafile writer, read back by a small parser of its
// own: the vertices to the last bit, every edge once, every face's signed
// edge loop tracing the triangle's corners in order, and the fixed marks.
#include "evolver_format.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "willmore/shapes.h"

namespace willmore {
namespace {

TEST(EvolverFormatTest, DatafileReadsBackToTheMesh) {
  TriangleMesh mesh = SubdividedIcosahedron(1);
  PerturbVertices(0.01, 4, &mesh);
  std::vector<char> fixed(mesh.num_vertices(), 0);
  fixed[3] = fixed[7] = 1;
  const std::string text = EvolverDatafile(mesh, fixed);
  EXPECT_NE(text.find("quantity willmore energy method circle_willmore global"),
            std::string::npos);
  EXPECT_NE(text.find("set facet tension 0"), std::string::npos);
  std::istringstream in(text);
  std::string line, section;
  std::map<int, Eigen::Vector3d> vertices;
  std::map<int, bool> is_fixed;
  std::map<int, std::pair<int, int>> edges;
  std::vector<std::vector<int>> faces;
  while (std::getline(in, line)) {
    if (line == "vertices" || line == "edges" || line == "faces" ||
        line == "read") {
      section = line;
      continue;
    }
    if (line.empty() || line.rfind("//", 0) == 0) continue;
    std::istringstream words(line);
    int id;
    if (!(words >> id)) continue;
    if (section == "vertices") {
      Eigen::Vector3d p;
      words >> p.x() >> p.y() >> p.z();
      std::string mark;
      is_fixed[id] = static_cast<bool>(words >> mark) && mark == "fixed";
      vertices[id] = p;
    } else if (section == "edges") {
      int a, b;
      words >> a >> b;
      edges[id] = {a, b};
    } else if (section == "faces") {
      std::vector<int> loop(3);
      words >> loop[0] >> loop[1] >> loop[2];
      faces.push_back(loop);
    }
  }
  ASSERT_EQ(static_cast<int>(vertices.size()), mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_EQ(vertices[v + 1], Eigen::Vector3d(mesh.positions.col(v))) << v;
    EXPECT_EQ(is_fixed[v + 1], fixed[v] != 0) << v;
  }
  // A closed mesh: every undirected edge once, 3F/2 of them.
  EXPECT_EQ(2 * edges.size(), 3u * mesh.num_triangles());
  ASSERT_EQ(static_cast<int>(faces.size()), mesh.num_triangles());
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int signed_edge = faces[f][c];
      ASSERT_NE(edges.count(std::abs(signed_edge)), 0u);
      auto [a, b] = edges[std::abs(signed_edge)];
      if (signed_edge < 0) std::swap(a, b);
      EXPECT_EQ(a, mesh.triangles(c, f) + 1) << "face " << f;
      EXPECT_EQ(b, mesh.triangles((c + 1) % 3, f) + 1) << "face " << f;
    }
  }
}

}  // namespace
}  // namespace willmore
