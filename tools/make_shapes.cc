// Writes the generated meshes that data/ ships, so that they can be
// remade exactly:
//
//   build/tools/make_shapes data
//
// ico4.obj           the icosahedron split linearly four times (W = 188.5)
// torus-coarse.obj   torus of revolution R = 1, r = 0.25 on a 6 x 12 grid,
//                    split linearly twice (the paper's torus example)
// pipe.obj           half of a torus R = 1, r = 0.25 (8 x 8 grid, split
//                    once) between two circular boundaries
// hexagon-hole.obj   a hexagonal patch of the triangular lattice (12 rings)
//                    on a sphere of radius 1.2 with a six-sided hole of 30
//                    edges (the paper's n-sided hole filling)
// sphere-hole.off    the projected icosphere of 4 levels with the cap
//                    z > 0.6 cut out (a curved hole with a known truth: the
//                    unit sphere)
// oblate-062.off     Icosphere(4) squashed along z to the reduced volume
//                    0.62 (the red blood cell's start; configs/rbc.flags)
// prolate-080.off    Icosphere(3) stretched along z to the reduced volume 0.8
// oblate-062-revolution.off
//                    the 40 x 80 latitude-longitude sphere squashed to the
//                    reduced volume 0.62 (configs/rbc-revolution.flags)
// moebius.off        a Moebius strip (48 x 6 quads, half-width 0.3)
// klein-bottle.off   the figure-8 Klein bottle, r = 3, on 48 x 24 quads
// torus-60x180.obj   torus of revolution R = 3, r = 1 on its 60 x 180 grid
//                    of curvature lines (the Clifford torus's start,
//                    configs/clifford.flags)
// sphere41k.obj      the noisy 40,962-vertex sphere of solver_benchmark
//                    (6 projected levels, radial noise 0.0095, seed 1)
#include <cstdio>
#include <exception>
#include <string>

#include "willmore/mesh_io.h"
#include "willmore/shapes.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_shapes FOLDER\n");
    return 1;
  }
  try {
    using namespace willmore;
    const std::string folder = argv[1];
    WriteMesh(folder + "/ico4.obj", SubdividedIcosahedron(4));
    WriteMesh(folder + "/sphere41k.obj", NoisySphere41k());
    WriteMesh(folder + "/torus-coarse.obj",
              SubdivideMidpoint(
                  SubdivideMidpoint(TorusOfRevolution(1, 0.25, 6, 12))));
    WriteMesh(folder + "/torus-60x180.obj", TorusOfRevolution(3, 1, 60, 180));
    WriteMesh(folder + "/pipe.obj",
              SubdivideMidpoint(TorusPipe(1, 0.25, 8, 8, M_PI)));
    WriteMesh(folder + "/hexagon-hole.obj", SphericalHexagon(12, 5, 1.2));
    const TriangleMesh sphere = Icosphere(4);
    std::vector<char> cap(sphere.num_triangles(), 0);
    for (int t = 0; t < sphere.num_triangles(); ++t) {
      for (int s = 0; s < 3; ++s)
        cap[t] |= sphere.positions(2, sphere.triangles(s, t)) > 0.6;
    }
    WriteMesh(folder + "/sphere-hole.off", RemoveTriangles(sphere, cap));
    WriteMesh(folder + "/oblate-062.off", Spheroid(4, 0.62, /*oblate=*/true));
    WriteMesh(folder + "/prolate-080.off", Spheroid(3, 0.8, /*oblate=*/false));
    WriteMesh(folder + "/oblate-062-revolution.off",
              ScaledToReducedVolume(LatitudeLongitudeSphere(40, 80), 0.62,
                                    /*oblate=*/true));
    WriteMesh(folder + "/moebius.off", MoebiusStrip(48, 6, 0.3));
    WriteMesh(folder + "/klein-bottle.off", KleinBottle(3, 48, 24));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "make_shapes: %s\n", error.what());
    return 1;
  }
  return 0;
}
