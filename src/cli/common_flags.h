// Flags shared by several commands, and the checks and loading they imply.
#ifndef WILLMORE_CLI_COMMON_FLAGS_H_
#define WILLMORE_CLI_COMMON_FLAGS_H_

#include <gflags/gflags.h>

#include <string>

#include "willmore/mesh.h"
#include "willmore/mesh_validation.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

DECLARE_string(input);
DECLARE_string(boundary);
DECLARE_string(free_loops);
DECLARE_bool(repair);
DECLARE_double(singular_sin);
DECLARE_bool(overwrite);

namespace willmore {
namespace cli {

// Thrown for bad flag values; main() prints it as one line and exits 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Refuses a flagfile line that is not a known --flag[=value] (gflags itself
// skips unknown flags there).  Relative paths in a flagfile resolve against
// the project root: the
// folder above the flagfile's configs/ folder (or the flagfile's own folder
// when it is not in one named configs), so that `--flagfile=configs/X.flags`
// works from any working directory.  Path flags also given directly on the
// command line are left alone.  Call after gflags has parsed `argv`.
void CheckFlagfiles(int argc, char** argv);

// Reads --input (with --repair); the repair summary goes to stderr.
TriangleMesh LoadInputMesh(MeshRepairReport* report);

// Energy options from --boundary, --free_loops and --singular_sin.
EnergyOptions EnergyOptionsFromFlags();
// Refuses --free_loops entries beyond the mesh's loops.
void CheckFreeLoops(const EnergyOptions& options, int num_loops);
// Refuses, naming --input, a mesh that cannot be oriented where `what`
// (a command or an option) needs an orientation.
void RequireOrientation(const MeshTopology& topology, const std::string& what);

// Refuses an output path that is the input (unless --overwrite) or lies in
// a folder that does not exist.  `flag` names the flag for the message.
void CheckOutputPath(const std::string& flag, const std::string& path);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_COMMON_FLAGS_H_
