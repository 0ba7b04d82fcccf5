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
#include <cstdio>
#include <string>

#include "willmore/mesh_io.h"
#include "willmore/shapes.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_shapes FOLDER\n");
    return 1;
  }
  using namespace willmore;
  const std::string folder = argv[1];
  TriangleMesh ico4 = Icosahedron();
  for (int i = 0; i < 4; ++i) ico4 = SubdivideMidpoint(ico4);
  WriteMesh(folder + "/ico4.obj", ico4);
  WriteMesh(
      folder + "/torus-coarse.obj",
      SubdivideMidpoint(SubdivideMidpoint(TorusOfRevolution(1, 0.25, 6, 12))));
  WriteMesh(folder + "/pipe.obj",
            SubdivideMidpoint(TorusPipe(1, 0.25, 8, 8, M_PI)));
  return 0;
}
