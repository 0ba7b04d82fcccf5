// Known patches: parts of a mesh away from its free region, as large as the
// region, whose positions are the truth.  ChooseRestoration frees them on the
// mesh's own triangles and rebuilds them with each candidate; FillHoles cuts
// them out and fills them as its holes are filled.  Internal to the library.
#ifndef WILLMORE_KNOWN_PATCHES_H_
#define WILLMORE_KNOWN_PATCHES_H_

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

#include "willmore/solve_region.h"

namespace willmore {

struct KnownPatches {
  // Rings from the held vertices to the deepest free one.
  int depth = 0;
  // Vertices of the free region's largest connected part.
  int patch_size = 0;
  // Each patch as a solve region: the patch's vertices free, the rings its
  // fair reads held.
  std::vector<SolveRegion> regions;
};

// At most `num_patches` patches of patch_size interior vertices each: balls
// of mesh rings about centres spread over the nearest ring at least
// 2 depth + 3 rings from the free region (the first centre there, each next
// the ring vertex farthest from those so far), so that a patch and the two
// held rings its fair reads stay clear of the damaged positions.  None when
// nothing is free, nothing free touches a held vertex, or no ring is that
// far.
KnownPatches SelectKnownPatches(const Eigen::Matrix3Xd& positions,
                                const Eigen::Matrix3Xi& triangles,
                                const std::vector<char>& fixed,
                                int num_patches);

// Calls score(p) for every patch p in [0, num_patches), each on one of at
// most num_threads threads (0: the hardware's): a patch's problem is small,
// so the patches, not the energy, are what runs in parallel.
void ScoreEachPatch(int num_patches, int num_threads,
                    const std::function<void(std::size_t)>& score);

}  // namespace willmore

#endif  // WILLMORE_KNOWN_PATCHES_H_
