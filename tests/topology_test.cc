#include "willmore/topology.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "willmore/shapes.h"

namespace willmore {
namespace {

TEST(TopologyTest, ClosedMeshCounts) {
  const TriangleMesh mesh = Icosphere(2);
  const MeshTopology topology = BuildTopology(mesh);
  EXPECT_TRUE(topology.is_closed());
  EXPECT_EQ(topology.num_interior_edges(), 3 * mesh.num_triangles() / 2);
  // Euler: V - E + F = 2.
  EXPECT_EQ(mesh.num_vertices() - topology.num_edges() + mesh.num_triangles(),
            2);
  // A torus grid of 6 x 9 vertices: 2 triangles a quad, every edge in two
  // triangles, and Euler characteristic 0 (genus 1).
  const TriangleMesh grid = TorusOfRevolution(1, 0.3, 6, 9);
  const MeshTopology torus = BuildTopology(grid);
  EXPECT_EQ(grid.num_vertices(), 6 * 9);
  EXPECT_EQ(grid.num_triangles(), 2 * 6 * 9);
  EXPECT_TRUE(torus.is_closed());
  EXPECT_EQ(2 * torus.num_edges(), 3 * grid.num_triangles());
  EXPECT_EQ(grid.num_vertices() - torus.num_edges() + grid.num_triangles(), 0);
}

// The diamond (k, j, l, i) is made of the triangles (i, j, l) and (j, i, k)
// as they appear in the mesh, up to rotation of their corners.
TEST(TopologyTest, DiamondsFollowTheFigureOneConvention) {
  const TriangleMesh mesh = SubdivideMidpoint(RegularPolygonFan(5));
  std::set<std::array<int, 3>> faces;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int r = 0; r < 3; ++r) {
      faces.insert({mesh.triangles(r, f), mesh.triangles((r + 1) % 3, f),
                    mesh.triangles((r + 2) % 3, f)});
    }
  }
  const MeshTopology topology = BuildTopology(mesh);
  ASSERT_FALSE(topology.diamonds.empty());
  for (const Diamond& d : topology.diamonds) {
    EXPECT_TRUE(faces.count({d.i(), d.j(), d.l()}));
    EXPECT_TRUE(faces.count({d.j(), d.i(), d.k()}));
  }
}

TEST(TopologyTest, BoundaryLoopsRingsAndClassification) {
  const TriangleMesh mesh = RegularPolygonFan(6);
  const MeshTopology topology = BuildTopology(mesh);
  ASSERT_EQ(topology.num_boundary_loops(), 1);
  EXPECT_EQ(topology.boundary_loops[0].size(), 6u);
  EXPECT_FALSE(topology.is_boundary_vertex(0));
  for (int v = 1; v <= 6; ++v) EXPECT_TRUE(topology.is_boundary_vertex(v));
  // The loop follows the boundary edges: v -> v + 1 (counter-clockwise).
  const std::vector<int>& loop = topology.boundary_loops[0];
  for (size_t m = 0; m < loop.size(); ++m) {
    EXPECT_EQ(loop[(m + 1) % loop.size()], loop[m] % 6 + 1);
  }
  // The centre's ring: all six, in counter-clockwise order.
  const int begin = topology.ring_offsets[0], end = topology.ring_offsets[1];
  ASSERT_EQ(end - begin, 6);
  for (int m = 0; m < 6; ++m) {
    const int a = topology.ring_neighbors[begin + m];
    const int b = topology.ring_neighbors[begin + (m + 1) % 6];
    EXPECT_EQ(b, a % 6 + 1);
  }
  // A boundary vertex: its two boundary neighbours first and last.
  const int b1 = topology.ring_offsets[1], e1 = topology.ring_offsets[2];
  ASSERT_EQ(e1 - b1, 3);
  EXPECT_EQ(topology.ring_neighbors[b1], 2);
  EXPECT_EQ(topology.ring_neighbors[e1 - 1], 6);
}

// A mesh made in memory with a vertex in no triangle is refused, not walked
// round forever.
TEST(TopologyTest, VertexInNoTriangleIsRefused) {
  TriangleMesh mesh = Icosahedron();
  mesh.triangles.conservativeResize(3, 10);  // vertex 3 loses its faces
  EXPECT_THROW(BuildTopology(mesh), std::invalid_argument);
}

// Each halfedge's opposite against a brute-force search over all pairs: the
// reversed edge, found in exactly one other triangle of a closed mesh.
TEST(TopologyTest, OppositeHalfedgesMatchABruteForcePairing) {
  TriangleMesh mesh = Icosphere(2);
  // Renumber the vertices backwards so that the smaller end of an edge is
  // not always the first-numbered.
  const int n = mesh.num_vertices();
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int c = 0; c < 3; ++c)
      mesh.triangles(c, t) = n - 1 - mesh.triangles(c, t);
  }
  const MeshTopology topology = BuildTopology(mesh);
  const int halfedges = 3 * mesh.num_triangles();
  ASSERT_EQ(static_cast<int>(topology.opposite.size()), halfedges);
  auto from = [&](int h) { return mesh.triangles(h % 3, h / 3); };
  auto to = [&](int h) { return mesh.triangles((h % 3 + 1) % 3, h / 3); };
  for (int h = 0; h < halfedges; ++h) {
    int found = -1, count = 0;
    for (int o = 0; o < halfedges; ++o) {
      if (from(o) == to(h) && to(o) == from(h)) {
        found = o;
        ++count;
      }
    }
    ASSERT_EQ(count, 1) << h;
    EXPECT_EQ(topology.opposite[h], found) << h;
  }
}

TEST(TopologyTest, AnEdgeInThreeTrianglesIsRefused) {
  // Three triangles on the edge (0, 1), made in memory without the
  // validator.
  TriangleMesh mesh;
  mesh.positions.resize(3, 5);
  mesh.positions << 0, 1, 0, 0, 1, 0, 0, 1, -1, 1, 0, 0, 0, 1, 1;
  mesh.triangles.resize(3, 3);
  mesh.triangles << 0, 1, 0, 1, 0, 1, 2, 3, 4;
  try {
    BuildTopology(mesh);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("non-manifold edge"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace willmore
