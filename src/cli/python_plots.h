// Pictures through matplotlib (Debian's python3-matplotlib, Agg backend:
// no display, no GPU).  matplotlib draws well-kept log plots and shaded
// triangle meshes with colour bars, so willmore writes the data and lets it
// draw rather than carrying a rasteriser of its own.
#ifndef WILLMORE_CLI_PYTHON_PLOTS_H_
#define WILLMORE_CLI_PYTHON_PLOTS_H_

#include <string>
#include <vector>

#include "willmore/mesh.h"

namespace willmore {
namespace cli {

// Throws UsageError, naming `flag`, unless python3 can import matplotlib
// (called before any work starts).
void CheckMatplotlib(const std::string& flag);

// compare.png (W against time) and iterations.png (W against iteration),
// one line per run, from compare.json in `out_dir`.
void PlotComparison(const std::string& out_dir);

// How RenderMesh colours the faces: by W_v, or plain grey, which shows the
// surface itself (what a denoiser did) rather than its energy.
enum class MeshColouring { kEnergy, kGrey };

// A shaded picture of `mesh` coloured by `values` (W_v) with a colour bar,
// or in grey, from an automatic camera; with `before`, the two side by side
// (the same colour scale).  Written atomically to `png`.
void RenderMesh(const TriangleMesh& mesh, const std::vector<double>& values,
                const TriangleMesh* before,
                const std::vector<double>* before_values,
                const std::string& title, const std::string& png,
                MeshColouring colouring = MeshColouring::kEnergy);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_PYTHON_PLOTS_H_
