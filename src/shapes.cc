#include "willmore/shapes.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>

#include "willmore/surface_constraints.h"

namespace willmore {
namespace {

TriangleMesh FromLists(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector3i>& faces) {
  TriangleMesh mesh;
  mesh.positions.resize(3, points.size());
  for (size_t v = 0; v < points.size(); ++v) mesh.positions.col(v) = points[v];
  mesh.triangles.resize(3, faces.size());
  for (size_t f = 0; f < faces.size(); ++f) mesh.triangles.col(f) = faces[f];
  return mesh;
}

}  // namespace

TriangleMesh Icosahedron() {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> points = {{-1, t, 0},  {1, t, 0},   {-1, -t, 0},
                                         {1, -t, 0},  {0, -1, t},  {0, 1, t},
                                         {0, -1, -t}, {0, 1, -t},  {t, 0, -1},
                                         {t, 0, 1},   {-t, 0, -1}, {-t, 0, 1}};
  for (Eigen::Vector3d& p : points) p.normalize();
  const std::vector<Eigen::Vector3i> faces = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  return FromLists(points, faces);
}

TriangleMesh Octahedron() {
  const std::vector<Eigen::Vector3d> points = {
      {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const std::vector<Eigen::Vector3i> faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4},
                                              {3, 0, 4}, {2, 0, 5}, {1, 2, 5},
                                              {3, 1, 5}, {0, 3, 5}};
  return FromLists(points, faces);
}

TriangleMesh TriangulatedCube() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) {
    points.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  }
  // Each face as a counter-clockwise quad seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Eigen::Vector3i> faces;
  for (const auto& q : quads) {
    faces.emplace_back(q[0], q[1], q[2]);
    faces.emplace_back(q[0], q[2], q[3]);
  }
  return FromLists(points, faces);
}

TriangleMesh SubdivideMidpoint(const TriangleMesh& mesh,
                               bool project_to_unit_sphere) {
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    points.push_back(mesh.positions.col(v));
  std::map<std::pair<int, int>, int> midpoint;
  auto middle = [&](int a, int b) {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    auto found = midpoint.find(key);
    if (found != midpoint.end()) return found->second;
    points.push_back((mesh.positions.col(a) + mesh.positions.col(b)) / 2);
    return midpoint[key] = static_cast<int>(points.size()) - 1;
  };
  std::vector<Eigen::Vector3i> faces;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const int a = mesh.triangles(0, f), b = mesh.triangles(1, f),
              c = mesh.triangles(2, f);
    const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    faces.emplace_back(a, ab, ca);
    faces.emplace_back(b, bc, ab);
    faces.emplace_back(c, ca, bc);
    faces.emplace_back(ab, bc, ca);
  }
  if (project_to_unit_sphere) {
    for (Eigen::Vector3d& p : points) p.normalize();
  }
  return FromLists(points, faces);
}

TriangleMesh Icosphere(int levels) {
  TriangleMesh mesh = Icosahedron();
  for (int i = 0; i < levels; ++i) mesh = SubdivideMidpoint(mesh, true);
  return mesh;
}

namespace {

// Two triangles (a, b, c) and (a, c, d) of the quad a b c d, appended.
// The triangles of a grid of `num_u` columns of `num_rows` points (point
// (i, j) at i * num_rows + j), closed around i with a twist: column
// num_u is column 0 with its rows reversed, j -> num_rows - 1 - j (a
// Moebius strip's seam, or a Klein bottle's).  With `periodic_rows` row
// num_rows is row 0 too.  Each quad (a, b, c, d) is cut into (a, b, c) and
// (a, c, d).
std::vector<Eigen::Vector3i> TwistedGridTriangles(int num_u, int num_rows,
                                                  bool periodic_rows) {
  const auto index = [num_rows](int i, int j) {
    return i * num_rows + (j % num_rows + num_rows) % num_rows;
  };
  std::vector<Eigen::Vector3i> triangles;
  const int num_quad_rows = periodic_rows ? num_rows : num_rows - 1;
  for (int i = 0; i < num_u; ++i) {
    for (int j = 0; j < num_quad_rows; ++j) {
      const bool seam = i + 1 == num_u;
      const int next = seam ? 0 : i + 1;
      const int j0 = seam ? num_rows - 1 - j : j;
      const int j1 = seam ? num_rows - 2 - j : j + 1;
      const int a = index(i, j), b = index(next, j0), c = index(next, j1),
                d = index(i, j + 1);
      triangles.emplace_back(a, b, c);
      triangles.emplace_back(a, c, d);
    }
  }
  return triangles;
}

}  // namespace

TriangleMesh MoebiusStrip(int num_around, int num_across, double width) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < num_around; ++i) {
    const double u = 2 * M_PI * i / num_around;
    for (int j = 0; j <= num_across; ++j) {
      const double s = width * (2.0 * j / num_across - 1);
      const double radius = 1 + s * std::cos(u / 2);
      points.emplace_back(radius * std::cos(u), radius * std::sin(u),
                          s * std::sin(u / 2));
    }
  }
  // Across the seam, column 0 comes back with s reversed.
  return FromLists(points, TwistedGridTriangles(num_around, num_across + 1,
                                                /*periodic_rows=*/false));
}

TriangleMesh KleinBottle(double r, int num_u, int num_v) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < num_u; ++i) {
    const double u = 2 * M_PI * i / num_u;
    for (int j = 0; j < num_v; ++j) {
      const double v = 2 * M_PI * (j + 0.5) / num_v;
      const double radius =
          r + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
      points.emplace_back(
          radius * std::cos(u), radius * std::sin(u),
          std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v));
    }
  }
  // Across the seam, v comes back as 2 pi - v: row num_v - 1 - j.
  return FromLists(points,
                   TwistedGridTriangles(num_u, num_v, /*periodic_rows=*/true));
}

TriangleMesh Spheroid(int levels, double reduced_volume, bool oblate) {
  return ScaledToReducedVolume(Icosphere(levels), reduced_volume, oblate);
}

TriangleMesh ScaledToReducedVolume(const TriangleMesh& sphere,
                                   double reduced_volume, bool oblate) {
  const auto scaled = [&sphere](double factor) {
    TriangleMesh mesh = sphere;
    mesh.positions.row(2) *= factor;
    return mesh;
  };
  const auto reduced = [](const TriangleMesh& mesh) {
    return ReducedVolume(
        AreaAndGradient(mesh.positions, mesh.triangles, nullptr),
        VolumeAndGradient(mesh.positions, mesh.triangles, nullptr));
  };
  // v falls monotonically as the factor leaves 1, either way.
  double near = 1, far = oblate ? 1e-3 : 1e3;
  for (int i = 0; i < 200 && std::abs(far - near) > 1e-15; ++i) {
    const double middle = oblate ? (near + far) / 2 : std::sqrt(near * far);
    if (reduced(scaled(middle)) > reduced_volume) {
      near = middle;
    } else {
      far = middle;
    }
  }
  return scaled((near + far) / 2);
}

namespace {

// Rings of num_minor points around the tube at the major angles
// u_i = span * i / num_major; closed around the axis when `closed`.
TriangleMesh TorusGrid(double R, double r, int num_minor, int num_major,
                       double span, bool closed) {
  const int rings = closed ? num_major : num_major + 1;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < rings; ++i) {
    const double u = span * i / num_major;
    for (int j = 0; j < num_minor; ++j) {
      const double v = 2 * M_PI * j / num_minor;
      points.emplace_back((R + r * std::cos(v)) * std::cos(u),
                          (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  auto index = [&](int i, int j) {
    return (i % rings) * num_minor + (j % num_minor);
  };
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < num_major; ++i) {
    for (int j = 0; j < num_minor; ++j) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                d = index(i, j + 1);
      faces.emplace_back(a, b, c);
      faces.emplace_back(a, c, d);
    }
  }
  return FromLists(points, faces);
}

}  // namespace

TriangleMesh TorusOfRevolution(double R, double r, int num_minor,
                               int num_major) {
  return TorusGrid(R, r, num_minor, num_major, 2 * M_PI, true);
}

TriangleMesh LatitudeLongitudeSphere(int num_bands, int num_around) {
  std::vector<Eigen::Vector3d> points = {Eigen::Vector3d::UnitZ()};
  for (int i = 1; i < num_bands; ++i) {
    const double theta = M_PI * i / num_bands;
    for (int j = 0; j < num_around; ++j) {
      const double phi = 2 * M_PI * j / num_around;
      points.emplace_back(std::sin(theta) * std::cos(phi),
                          std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  points.push_back(-Eigen::Vector3d::UnitZ());
  const int south = static_cast<int>(points.size()) - 1;
  auto at = [&](int ring, int j) {
    return 1 + (ring - 1) * num_around + (j % num_around);
  };
  // Outward: from a corner, the next one to the south, then the one to the
  // east.
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < num_around; ++j) {
    faces.emplace_back(0, at(1, j), at(1, j + 1));
    for (int i = 1; i + 1 < num_bands; ++i) {
      faces.emplace_back(at(i, j), at(i + 1, j), at(i, j + 1));
      faces.emplace_back(at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
    }
    faces.emplace_back(at(num_bands - 1, j), south, at(num_bands - 1, j + 1));
  }
  return FromLists(points, faces);
}

TriangleMesh TorusPipe(double R, double r, int num_minor, int num_major,
                       double major_angle) {
  return TorusGrid(R, r, num_minor, num_major, major_angle, false);
}

TriangleMesh RegularPolygonFan(int n) {
  std::vector<Eigen::Vector3d> points = {Eigen::Vector3d::Zero()};
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * i / n;
    points.emplace_back(std::cos(angle), std::sin(angle), 0);
  }
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < n; ++i) faces.emplace_back(0, 1 + i, 1 + (i + 1) % n);
  return FromLists(points, faces);
}

TriangleMesh SphericalHexagon(int rings, int hole_rings, double sphere_radius) {
  auto hex_distance = [](int a, int b) {
    return std::max({std::abs(a), std::abs(b), std::abs(a + b)});
  };
  const double h = 1.0 / rings;
  const double centre_z = -std::sqrt(sphere_radius * sphere_radius - 1);
  std::vector<Eigen::Vector3d> points;
  std::map<std::pair<int, int>, int> index;
  for (int a = -rings; a <= rings; ++a) {
    for (int b = -rings; b <= rings; ++b) {
      if (hex_distance(a, b) > rings || hex_distance(a, b) < hole_rings)
        continue;
      const double x = h * (a + 0.5 * b), y = h * (std::sqrt(3.0) / 2 * b);
      const double z =
          centre_z + std::sqrt(sphere_radius * sphere_radius - x * x - y * y);
      index[{a, b}] = static_cast<int>(points.size());
      points.emplace_back(x, y, z);
    }
  }
  std::vector<Eigen::Vector3i> faces;
  auto add = [&](std::pair<int, int> p, std::pair<int, int> q,
                 std::pair<int, int> r) {
    if (index.count(p) && index.count(q) && index.count(r))
      faces.emplace_back(index[p], index[q], index[r]);
  };
  for (int a = -rings; a < rings; ++a) {
    for (int b = -rings; b < rings; ++b) {
      add({a, b}, {a + 1, b}, {a, b + 1});
      add({a + 1, b}, {a + 1, b + 1}, {a, b + 1});
    }
  }
  return FromLists(points, faces);
}

TriangleMesh RemoveTriangles(const TriangleMesh& mesh,
                             const std::vector<char>& remove) {
  std::vector<int> new_index(mesh.num_vertices(), -1);
  std::vector<int> kept_faces;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    if (remove[t]) continue;
    kept_faces.push_back(t);
    for (int s = 0; s < 3; ++s) new_index[mesh.triangles(s, t)] = 0;
  }
  TriangleMesh result;
  int count = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (new_index[v] >= 0) new_index[v] = count++;
  }
  result.positions.resize(3, count);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (new_index[v] < 0) continue;
    result.positions.col(new_index[v]) = mesh.positions.col(v);
    if (!mesh.file_vertex.empty())
      result.file_vertex.push_back(mesh.file_vertex[v]);
  }
  for (const auto& [name, values] : mesh.vertex_properties) {
    Eigen::VectorXd kept(count);
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (new_index[v] >= 0) kept[new_index[v]] = values[v];
    }
    result.vertex_properties[name] = kept;
  }
  result.triangles.resize(3, static_cast<int>(kept_faces.size()));
  for (size_t f = 0; f < kept_faces.size(); ++f) {
    for (int s = 0; s < 3; ++s)
      result.triangles(s, f) = new_index[mesh.triangles(s, kept_faces[f])];
    if (!mesh.file_face.empty())
      result.file_face.push_back(mesh.file_face[kept_faces[f]]);
  }
  return result;
}

TriangleMesh SubdividedIcosahedron(int levels) {
  TriangleMesh mesh = Icosahedron();
  for (int i = 0; i < levels; ++i) mesh = SubdivideMidpoint(mesh);
  return mesh;
}

TriangleMesh NoisySphere41k() { return NoisyIcosphere(6, 0.0095, 1); }

TriangleMesh NoisyIcosphere(int levels, double amplitude, unsigned seed) {
  TriangleMesh mesh = Icosphere(levels);
  TriangleMesh noise = mesh;
  noise.positions.setZero();
  PerturbVertices(amplitude, seed, &noise);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    mesh.positions.col(v) *= 1 + noise.positions(0, v);
  return mesh;
}

void PerturbVertices(double amplitude, unsigned seed, TriangleMesh* mesh) {
  // mt19937's output is fixed by the standard; the distributions are not,
  // so the offset is formed here.
  std::mt19937 generator(seed);
  for (int v = 0; v < mesh->num_vertices(); ++v) {
    for (int c = 0; c < 3; ++c) {
      const double unit = generator() / 4294967296.0;  // in [0, 1)
      mesh->positions(c, v) += amplitude * (2 * unit - 1);
    }
  }
}

TriangleMesh OpenCylinder(int n, int rings) {
  TriangleMesh mesh;
  mesh.positions.resize(3, n * rings + 1);
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < n; ++k) {
      const double angle = 2 * M_PI * k / n;
      mesh.positions.col(r * n + k) =
          Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.01 * r);
    }
  }
  const int centre = n * rings;
  mesh.positions.col(centre) = Eigen::Vector3d(0, 0, -0.01);
  mesh.triangles.resize(3, 2 * n * (rings - 1) + n);
  int f = 0;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int k = 0; k < n; ++k) {
      const int a = r * n + k, b = r * n + (k + 1) % n;
      mesh.triangles.col(f++) = Eigen::Vector3i(a, b, b + n);
      mesh.triangles.col(f++) = Eigen::Vector3i(a, b + n, a + n);
    }
  }
  for (int k = 0; k < n; ++k)
    mesh.triangles.col(f++) = Eigen::Vector3i(centre, (k + 1) % n, k);
  return mesh;
}

}  // namespace willmore
