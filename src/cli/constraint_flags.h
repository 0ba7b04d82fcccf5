// The area and volume constraints of minimize and flow (--keep_area,
// --keep_volume, --area, --volume, --reduced_volume), and their part of the
// report.
#ifndef WILLMORE_CLI_CONSTRAINT_FLAGS_H_
#define WILLMORE_CLI_CONSTRAINT_FLAGS_H_

#include <gflags/gflags.h>

#include "json_writer.h"
#include "willmore/mesh.h"
#include "willmore/surface_constraints.h"
#include "willmore/willmore_energy.h"

DECLARE_bool(keep_volume);

namespace willmore {
namespace cli {

// Whether any of the constraint flags was given.
bool ConstraintFlagsGiven();

// The targets for `mesh` (read from --input), or none; refuses in one line
// a bad value, two ways of setting one measure, constraints with
// --boundary=free, and a volume on a mesh that is open or not consistently
// oriented.
SurfaceConstraints ConstraintsFromFlags(const TriangleMesh& mesh,
                                        const EnergyOptions& energy);

// The report's "constraints" object: targets, values, the largest relative
// violation, and the multipliers of grad W = p grad V - sigma grad A.
void WriteConstraintReport(const ConstraintReport& report, JsonWriter* json);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_CONSTRAINT_FLAGS_H_
