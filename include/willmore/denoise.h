// Willmore denoising: one backward-Euler step of Willmore flow from the
// noisy surface, taken along the vertex normals, at a time step the user
// reads in edge lengths, with the enclosed volume held.
//
// The step minimises
//
//   F(s) = W(x0 + N s) + (1 / (2 tau)) sum_v m_v |x_v - x0_v|^2,
//   tau = (scale h)^2,
//
// over one scalar s_v per free vertex: x_v = b_v + s_v n_v moves vertex v
// along the line through its base point b_v (at first the noisy position
// x0_v) in the direction of its unit area-weighted normal n_v.  h is the
// median edge length of the input and m_v the barycentric vertex area over
// its mean, so F, and with it the result, does not change when the mesh is
// scaled (W is scale-invariant) or refined (m_v and h follow the sampling).
//
// Why this form, measured by tools/denoise_benchmark against the truth:
// - A backward-Euler step is stiff: the data term anchors the smooth modes,
//   while the noise, whose W-curvature grows as 1 / h^2, is damped first.
//   Many flow steps instead let the global shape drift toward a rounder
//   Willmore surface (a spot that grew by 9.6%).
// - W sees circles, not lengths: left free, vertices slide tangentially
//   and triangles degenerate.  Moving along the normals alone keeps every
//   triangle of the input's shape up to the noise removed.
// - The data term is the proximal term of a backward-Euler step with
//   dt = tau, so its Hessian is at least I / tau and the step's condition
//   number is bounded independently of the mesh size: LBFGS converges in a
//   bounded number of iterations, and the cost is linear in the vertices.
// - `normal_updates` re-linearises: the normals of the result replace the
//   noisy ones, and the step is taken again from the result, still anchored
//   to x0.
// - W is scale-invariant, so a closed mesh with nothing held is rescaled
//   about its centroid to its input's enclosed volume at no cost in W.
#ifndef WILLMORE_DENOISE_H_
#define WILLMORE_DENOISE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "willmore/solve_summary.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct DenoiseOptions {
  // 0: the flow time is chosen by the discrepancy principle (below).  > 0:
  // a fixed flow time tau = (scale h)^2, in `steps` equal steps.
  double scale = 0;
  int steps = 2;
  // Each fixed step anchored to the last one's result (Willmore flow for
  // the time tau), else all to the noisy input (one Tikhonov step).
  bool flow = true;
  // The discrepancy principle: backward-Euler steps of sqrt(tau) =
  // first_step h, doubling, until the area-weighted RMS distance to the
  // input reaches `discrepancy` times the noise: `noise` median edges if
  // > 0, else EstimateNormalNoise's estimate.  At most max_steps steps; the
  // last is cut back to land on the target.
  double noise = 0;
  double discrepancy = 1;
  double first_step = 0.3;
  int max_steps = 12;
  // Move each vertex along its normal only (else in all three directions).
  bool normal_motion = true;
  // Rescale a closed mesh with nothing held to its input's volume.
  bool keep_volume = true;
  // LBFGS iterations per step, and its relative tolerance on F: a step
  // stopped at 10 iterations left the noisy torus at 0.10 h from the truth,
  // at 40 at 0.054 h, at 100 at 0.050 h (tools/denoise_benchmark).
  int max_iterations = 50;
  double function_tolerance = 1e-5;
};

struct DenoiseSummary {
  SolveSummary solve;  // W's trace over all steps; final_W after rescaling
  double tau = 0;      // the flow time, in squared length units
  double median_edge = 0;
  double noise = 0;  // the noise taken for the discrepancy principle
  double moved = 0;  // the RMS distance the flow moved the surface
  double volume_before = 0, volume_after = 0;  // closed meshes only
  bool volume_rescaled = false;
  int solves = 0;
  int capped_steps = 0;  // steps whose solve reached max_iterations
};

// The standard deviation of independent noise along the normals, estimated
// robustly from the mesh alone (the median of second differences of the
// vertices' offsets from their rings, scaled to the deviation).
double EstimateNormalNoise(const Eigen::Matrix3Xd& positions,
                           const Eigen::Matrix3Xi& triangles);

// True when `options` can be used; otherwise false with the reason.
bool ValidateDenoiseOptions(const DenoiseOptions& options, std::string* why);

// Denoises `positions` in place; vertices with fixed[v] != 0 stay.  The
// energy must have been built on a mesh with these `triangles`.
DenoiseSummary Denoise(const WillmoreEnergy& energy,
                       const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed,
                       const DenoiseOptions& options,
                       const StoppingRules& rules, Eigen::Matrix3Xd* positions);

// Unit area-weighted vertex normals (zero for a vertex in no triangle).
Eigen::Matrix3Xd VertexNormals(const Eigen::Matrix3Xd& positions,
                               const Eigen::Matrix3Xi& triangles);

}  // namespace willmore

#endif  // WILLMORE_DENOISE_H_
