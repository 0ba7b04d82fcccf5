// Reading and writing triangle meshes: OBJ, OFF, PLY (ASCII and binary)
// and STL in; OBJ, OFF and PLY out.
//
// OBJ, OFF and PLY are parsed here in double precision: OpenMesh 9's readers
// store coordinates as float, which would cost the energy seven digits, and
// drop faces with bad indices silently.  STL (float32 by definition) goes
// through OpenMesh.  Every input then passes the checks of
// mesh_validation.h.
#ifndef WILLMORE_MESH_IO_H_
#define WILLMORE_MESH_IO_H_

#include <Eigen/Core>
#include <map>
#include <string>

#include "willmore/mesh.h"
#include "willmore/mesh_validation.h"

namespace willmore {

// Reads and validates a mesh; the format follows the file's extension
// (.obj, .off, .ply, .stl, any case).  Throws InputError with a one-line
// message that starts with `path`.
TriangleMesh ReadMesh(const std::string& path,
                      const MeshRepairOptions& options = {},
                      MeshRepairReport* report = nullptr);

// Writes OBJ, OFF or PLY by extension, atomically (atomic_file.h).
// Coordinates are written in the shortest form that reads back exactly.
// Per-vertex scalars go into PLY as double vertex properties (for example
// "quality", which MeshLab shows as a colour map) and are ignored by the
// other formats.  Throws std::runtime_error naming `path` on failure.
void WriteMesh(
    const std::string& path, const TriangleMesh& mesh,
    const std::map<std::string, Eigen::VectorXd>& vertex_scalars = {});

// The lower-case extension of `path` without its dot ("" if none).
std::string FileExtension(const std::string& path);

}  // namespace willmore

#endif  // WILLMORE_MESH_IO_H_
