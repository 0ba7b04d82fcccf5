#include "willmore/restoration.h"

#include <limits>
#include <string>

#include "willmore/classical_smoothing.h"
#include "willmore/denoise.h"
#include "willmore/errors.h"
#include "willmore/solve_region.h"
#include "willmore/vertex_constraints.h"

namespace willmore {

bool ValidateRestorationOptions(const RestorationOptions& options,
                                std::string* why) {
  if (!(options.scale > 0)) {
    *why = "the restoration scale must be > 0 (inf: the Willmore patch)";
  } else if (options.rounds <= 0) {
    *why = "the number of restoration rounds must be > 0";
  } else if (options.max_iterations <= 0) {
    *why = "the iteration limit of a restoration round must be > 0";
  } else if (!(options.function_tolerance > 0)) {
    *why = "the function tolerance must be > 0";
  } else {
    return true;
  }
  return false;
}

void CheckRestorationSelection(const Eigen::Matrix3Xi& triangles,
                               const std::vector<char>& fixed) {
  const int unheld = FreeVerticesWithoutHeldSurroundings(triangles, fixed);
  if (unheld > 0) {
    throw OptionsError(
        "the selection frees " + std::to_string(unheld) +
        " vertices with no held vertex around their part of the mesh; a "
        "restoration rebuilds a region from the surface around it (for a "
        "whole closed part, use minimize, or denoise with the same "
        "selection)");
  }
}

SolveSummary RestoreAlongNormals(const TriangleMesh& mesh,
                                 const WillmoreEnergy& energy,
                                 const EnergyOptions& energy_options,
                                 const std::vector<char>& fixed,
                                 const RestorationOptions& options,
                                 const StoppingRules& rules,
                                 Eigen::Matrix3Xd* positions) {
  if (options.bilaplacian_start)
    CheckRestorationSelection(mesh.triangles, fixed);
  const double start_W = energy.Evaluate(*positions);
  SolveSummary summary = SolveOverFreeRegion(
      mesh, energy, energy_options, fixed, rules,
      [&options](const WillmoreEnergy& e, const Eigen::Matrix3Xi& triangles,
                 const std::vector<char>& f, const StoppingRules& r,
                 Eigen::Matrix3Xd* x) {
        if (options.bilaplacian_start)
          BiLaplacianFair(triangles, f, options.start_weights, x);
        // Backward-Euler steps along the normals; of infinite time, the
        // minimisation of W along them.
        DenoiseOptions along;
        along.scale = options.scale;
        along.steps = options.rounds;
        along.flow = true;
        along.tangential_stiffness = std::numeric_limits<double>::infinity();
        along.keep_volume = false;
        // The fair start has no turned faces to keep from turning
        // (the benchmark's figures are without the orientation term).
        along.orientation_weight = 0;
        along.max_iterations = options.max_iterations;
        along.function_tolerance = options.function_tolerance;
        return Denoise(e, triangles, f, along, r, x).solve;
      },
      positions);
  // The damaged input's W, not the start's: what the restoration changed.
  summary.initial_W = start_W;
  return summary;
}

}  // namespace willmore
