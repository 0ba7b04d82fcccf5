// The selection flags of restore, denoise and compare: which vertices are
// free to move.
#include "selection_flags.h"

#include <sstream>

#include "command_flags.h"
#include "common_flags.h"
#include "solve_flags.h"
#include "willmore/errors.h"
#include "willmore/vertex_constraints.h"
#include "willmore/vertex_selection.h"

WILLMORE_PATH_FLAG(free_vertices, "", kSelectingCommands,
                   "file of the free vertices' 0-based indices (as in the "
                   "mesh file), one a line.");
WILLMORE_PATH_FLAG(free_faces, "", kSelectingCommands,
                   "file of 0-based face indices; all their vertices are "
                   "free.");
WILLMORE_FLAG(string, free_sphere, "", kSelectingCommands,
              "x,y,z,r: the vertices inside are free.");
WILLMORE_FLAG(string, free_property, "", kSelectingCommands,
              "a PLY vertex property; non-zero means free.");

namespace willmore {
namespace cli {

int NumSelectionFlagsGiven() {
  return !FLAGS_free_vertices.empty() + !FLAGS_free_faces.empty() +
         !FLAGS_free_sphere.empty() + !FLAGS_free_property.empty();
}

bool SelectionFlagGiven() { return NumSelectionFlagsGiven() > 0; }

namespace {

// --free_sphere as (x, y, z, r); refuses anything else.
Eigen::Vector4d FreeSphereFromFlag() {
  std::stringstream stream(FLAGS_free_sphere);
  char comma[3];
  Eigen::Vector4d sphere;
  if (!(stream >> sphere[0] >> comma[0] >> sphere[1] >> comma[1] >> sphere[2] >>
        comma[2] >> sphere[3]) ||
      comma[0] != ',' || comma[1] != ',' || comma[2] != ',' ||
      !(sphere[3] > 0) || !stream.eof()) {
    throw UsageError("--free_sphere must be x,y,z,r with r > 0, not '" +
                     FLAGS_free_sphere + "'");
  }
  return sphere;
}

}  // namespace

void CheckSelectionFlags() {
  if (NumSelectionFlagsGiven() > 1) {
    throw UsageError(
        "give at most one of --free_vertices, --free_faces, --free_sphere "
        "and --free_property");
  }
  if (!FLAGS_free_sphere.empty()) FreeSphereFromFlag();
}

std::vector<char> FixedVerticesFromFlags(const TriangleMesh& mesh,
                                         const MeshTopology& topology,
                                         const EnergyOptions& options) {
  if (!SelectionFlagGiven())
    return FixedVerticesFor(topology, options, FLAGS_fixed_rings);
  std::vector<char> free;
  if (!FLAGS_free_vertices.empty()) {
    free = FreeVerticesFromFile(FLAGS_free_vertices, mesh);
  } else if (!FLAGS_free_faces.empty()) {
    free = FreeFaceVerticesFromFile(FLAGS_free_faces, mesh);
  } else if (!FLAGS_free_sphere.empty()) {
    const Eigen::Vector4d sphere = FreeSphereFromFlag();
    free = FreeVerticesInSphere(mesh, sphere.head<3>(), sphere[3]);
  } else {
    try {
      free = FreeVerticesFromProperty(mesh, FLAGS_free_property);
    } catch (const InputError& error) {
      throw InputError(FLAGS_input + ": " + error.what());
    }
  }
  std::vector<char> fixed(free.size());
  for (size_t v = 0; v < free.size(); ++v) fixed[v] = !free[v];
  return fixed;
}

}  // namespace cli
}  // namespace willmore
