// Surface Evolver datafiles (Brakke; Debian's evolver-nox), for running the
// same mesh through Evolver's circle_willmore, the same energy: its value is
// W_bobenko = W / 2.
#ifndef WILLMORE_EVOLVER_FORMAT_H_
#define WILLMORE_EVOLVER_FORMAT_H_

#include <string>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {

// The datafile text: the named quantity
//   quantity willmore energy method circle_willmore global
// the vertices (1-based; " fixed" where fixed[v] != 0, fixed may be empty),
// each edge once, the faces as signed edge loops in the mesh's orientation,
// and a read section that sets the facet tension to 0, so that W_bobenko
// is the whole energy.
std::string EvolverDatafile(const TriangleMesh& mesh,
                            const std::vector<char>& fixed = {});

}  // namespace willmore

#endif  // WILLMORE_EVOLVER_FORMAT_H_
