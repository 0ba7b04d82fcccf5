// Meshes built from formulas: the test shapes of the paper and of the test
// suite, and the inputs of the benchmarks.
#ifndef WILLMORE_SHAPES_H_
#define WILLMORE_SHAPES_H_

#include <vector>

#include "willmore/mesh.h"

namespace willmore {

// Regular icosahedron inscribed in the unit sphere (12 vertices, 20 faces).
TriangleMesh Icosahedron();

// The icosahedron split linearly `levels` times (midpoints left on the flat
// faces): the paper's ico4 start for levels = 4 (2562 vertices, W = 188.5).
TriangleMesh SubdividedIcosahedron(int levels);
// Regular octahedron with vertices +-e_x, +-e_y, +-e_z.
TriangleMesh Octahedron();
// The cube [-1, 1]^3, each square cut into two triangles by a diagonal.
TriangleMesh TriangulatedCube();

// Splits every triangle into four at its edge midpoints.  With
// `project_to_unit_sphere`, every vertex is then moved to the unit sphere.
TriangleMesh SubdivideMidpoint(const TriangleMesh& mesh,
                               bool project_to_unit_sphere = false);
// The icosahedron subdivided `levels` times with projection to the unit
// sphere (10 * 4^levels + 2 vertices).
TriangleMesh Icosphere(int levels);

// A Moebius strip: the segment s in [-width, width] at distance 1 from the
// z axis, turned by u / 2 about the circle's tangent as it goes once round
// (u in [0, 2 pi)): (1 + s cos(u/2)) (cos u, sin u) and z = s sin(u/2), on
// `num_around` x `num_across` quads cut by diagonals.  The seam glues
// (2 pi, s) to (0, -s), so no orientation of the faces agrees everywhere.
TriangleMesh MoebiusStrip(int num_around, int num_across, double width);

// The figure-8 immersion of the Klein bottle, radius r > 2:
//   x, y = (r + cos(u/2) sin v - sin(u/2) sin 2v) (cos u, sin u),
//   z = sin(u/2) sin v + cos(u/2) sin 2v,
// u, v in [0, 2 pi), sampled at the half steps v = 2 pi (j + 1/2) / num_v
// (so that no vertex lies on the self-intersection circle v = 0, pi), on
// quads cut by diagonals.  (u + 2 pi, v) is (u, 2 pi - v): closed, and not
// orientable.  num_v must be even.
TriangleMesh KleinBottle(double r, int num_u, int num_v);

// The unit sphere on a latitude-longitude grid: the two poles and
// `num_bands` - 1 parallels of `num_around` vertices, uniform in the polar
// angle; each quad (a cyclic trapezoid) is cut by one diagonal, the caps
// are fans.  A mesh of revolution about the z axis
// (surface_of_revolution.h).
TriangleMesh LatitudeLongitudeSphere(int num_bands, int num_around);

// Icosphere(levels) scaled along z until its reduced volume
// 6 sqrt(pi) V / A^(3/2) (surface_constraints.h) is `reduced_volume`, in
// (0, 1): squashed (oblate, the start of the red blood cell) or stretched
// (prolate).  The scale is found by bisection on the mesh's own measures,
// to 1e-12.
TriangleMesh Spheroid(int levels, double reduced_volume, bool oblate);
// The same for any closed mesh round the z axis (Spheroid's is the
// icosphere).
TriangleMesh ScaledToReducedVolume(const TriangleMesh& sphere,
                                   double reduced_volume, bool oblate);

// A torus of revolution around the z axis, with centre-line radius R and
// tube radius r, sampled on the grid of its curvature lines: `num_minor`
// samples around the tube, `num_major` around the axis.  Each quad (a
// cyclic trapezoid) is cut by one diagonal.
TriangleMesh TorusOfRevolution(double R, double r, int num_minor,
                               int num_major);

// The part of that torus with angle around the axis in [0, major_angle]:
// a bent pipe between two circular boundaries (num_major + 1 rings).
TriangleMesh TorusPipe(double R, double r, int num_minor, int num_major,
                       double major_angle);

// A regular n-gon of circumradius 1 in the xy plane, fanned from its centre
// (vertex 0).
TriangleMesh RegularPolygonFan(int n);

// A hexagonal patch of the regular triangular lattice with spacing
// 1 / rings, lifted onto the sphere of radius `sphere_radius` centred at
// (0, 0, -sqrt(sphere_radius^2 - 1)) (so that the outer corners lie at
// height 0 and the centre on top), with the lattice points at hexagonal
// distance below `hole_rings` from the centre cut out: a smooth curved
// surface with a six-sided hole of 6 hole_rings edges.  hole_rings = 0
// leaves it whole.
TriangleMesh SphericalHexagon(int rings, int hole_rings, double sphere_radius);

// An open cylinder of radius 1 around the z axis: `n` vertices around,
// `rings` rings 0.01 apart from z = 0 up, the bottom closed by a fan to a
// centre just below it, the top ring an n-edge circular hole.
TriangleMesh OpenCylinder(int n, int rings);

// The mesh without the triangles marked in `remove`; vertices no triangle
// uses any more are dropped (file_vertex and file_face follow).
TriangleMesh RemoveTriangles(const TriangleMesh& mesh,
                             const std::vector<char>& remove);

// Icosphere(levels) with every vertex moved radially by the factor
// 1 + u, u uniform in [-amplitude, amplitude] (the x offset of
// PerturbVertices with `seed`): the noisy spheres of the issues' targets.
TriangleMesh NoisyIcosphere(int levels, double amplitude, unsigned seed);

// The benchmarks' noisy 40,962-vertex sphere: NoisyIcosphere(6, 0.0095, 1),
// W0 = 29259 (the sphere had 27994).
TriangleMesh NoisySphere41k();

// Moves every vertex by a uniform random offset in [-amplitude, amplitude]^3
// from a fixed seed, so that a test sees the same mesh on every machine.
void PerturbVertices(double amplitude, unsigned seed, TriangleMesh* mesh);

}  // namespace willmore

#endif  // WILLMORE_SHAPES_H_
