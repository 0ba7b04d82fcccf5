// libFuzzer target: the mesh readers and the validator on arbitrary bytes.
//
// The first byte picks the format (OBJ, OFF, PLY, STL); the rest is the
// file (STL is read from a file: the bytes go to a private temporary one).
// Every outcome must be a mesh or an InputError: no crash, no hang, no
// sanitizer report.  A mesh that passes must also have a topology and a
// finite energy.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "willmore/mesh_validation.h"
#include "willmore/polygon_soup.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string contents(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace willmore;
  PolygonSoup soup;
  try {
    switch (data[0] % 4) {
      case 0:
        soup = ReadObj("fuzz.obj", contents);
        break;
      case 1:
        soup = ReadOff("fuzz.off", contents);
        break;
      case 2:
        soup = ReadPly("fuzz.ply", contents);
        break;
      default: {
        static const std::string path = [] {
          char folder[] = "/tmp/willmore-fuzz-XXXXXX";
          if (mkdtemp(folder) == nullptr) std::abort();
          return std::string(folder) + "/fuzz.stl";
        }();
        {
          std::ofstream out(path, std::ios::binary | std::ios::trunc);
          out << contents;
        }
        soup = ReadStl(path);
        break;
      }
    }
  } catch (const InputError&) {
    return 0;
  }
  for (bool repair : {false, true}) {
    try {
      MeshRepairOptions options;
      options.repair = repair;
      const TriangleMesh mesh = BuildTriangleMesh(soup, "fuzz", options);
      const MeshTopology topology = BuildTopology(mesh);
      const double W =
          WillmoreEnergy(topology, EnergyOptions()).Evaluate(mesh.positions);
      if (!std::isfinite(W)) __builtin_trap();
    } catch (const InputError&) {
    }
  }
  return 0;
}
