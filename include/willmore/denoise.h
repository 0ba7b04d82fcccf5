// Willmore denoising: backward-Euler steps of Willmore flow from the noisy
// surface, each vertex moving in the frame of its normal, for as long as it
// takes to move the surface as far as the noise, with the enclosed volume
// held.  Every length is read in median edge lengths h.
//
// Each step, from x_t, minimises
//
//   F(x) = W(x) + (1 / (2 tau)) sum_v d_v^T P_v d_v,   d_v = x_v - x_t,v,
//   P_v = n_v n_v^T + k (I - n_v n_v^T),
//
// over the free vertices, with n_v the unit area-weighted normal at x_t and
// k the tangential stiffness (infinite: one unknown per vertex, along n_v).
// Like W, a sum of one W_v per vertex, the data term counts every vertex
// once.  The first step has tau = (first_step h)^2; tau doubles each step
// until the RMS distance to the input reaches the noise (the discrepancy
// principle: the noise given, or estimated from the mesh), and the last
// step is cut back to land there.  Or, with `scale`, a fixed time.
//
// Why this form, measured by tools/denoise_benchmark against the truth:
// - Backward-Euler steps are stiff: the data term anchors the smooth modes,
//   while the noise, whose W-curvature grows as 1 / h^2, is damped first.
//   Letting the flow run on instead lets the global shape drift toward a
//   rounder Willmore surface (a spot that grew by 9.6%, bob_small pushed
//   0.4 h off the truth at scale 3): the discrepancy stop serves both bob
//   and the sphere, which no fixed time does.
// - W sees circles, not lengths: weakly held, vertices slide tangentially
//   and triangles degenerate; a stiff tangential term lets W lower the part
//   of it that comes from the sampling (the clean spot has W = 570, the
//   clean camel-head 11519) without moving vertices off the surface.
// - The data term is the proximal term of a backward-Euler step, so its
//   Hessian is at least I / tau and the step's condition number is bounded
//   independently of the mesh size: LBFGS converges in a bounded number of
//   iterations, and the cost is linear in the vertices.  The unknowns are
//   in units of h, so a scaled copy of the mesh takes the same steps.
// - W is scale-invariant, so a closed mesh with nothing held is rescaled
//   about its centroid to its input's enclosed volume at no cost in W.
#ifndef WILLMORE_DENOISE_H_
#define WILLMORE_DENOISE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "willmore/mesh.h"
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
  // first_step h, doubling, until the RMS distance over the vertices to the
  // input reaches `discrepancy` times the noise: `noise` median edges if
  // > 0, else EstimateNormalNoise's estimate.  At most max_steps steps; the
  // last is cut back to land on the target.
  double noise = 0;
  double discrepancy = 1;
  double first_step = 0.3;
  int max_steps = 12;
  // Each vertex moves in the frame of its normal, the data term's
  // tangential part weighted by this stiffness: infinity moves along the
  // normals only, 1 is the isotropic backward-Euler step.  W sees circles,
  // not lengths: with a weak tangential term (0.03-0.1) it slides vertices
  // until triangles degenerate (spot 0.098 h from the truth, max 1.4 h).
  // On meshes with thin triangles a little sliding lets W lower its
  // sampling part without moving off the surface: at 0.2 h noise, spot
  // comes to 0.066 h with 10 against 0.077 h along the normals alone,
  // camel-head 0.098 h against 0.120 h (tools/denoise_benchmark).
  double tangential_stiffness = 10;
  // Rescale a closed mesh with nothing held to its input's volume.
  bool keep_volume = true;
  // LBFGS iterations per step, and its relative tolerance on F: a step
  // stopped at 10 iterations left the noisy torus at 0.10 h from the truth,
  // at 40 at 0.054 h, at 100 at 0.050 h (tools/denoise_benchmark).
  int max_iterations = 50;
  double function_tolerance = 1e-5;
  // LBFGS's memory.  Its inverse-Hessian product, which streams the
  // history through memory, is most of Ceres' time an iteration on a large
  // mesh: the 100k torus of tools/denoise_benchmark --speed took 2.81 s at
  // 10 against 3.61 s at Ceres' default of 20, with the same distance to
  // the truth (0.041 h).  On the benchmark's 32 rows the mean distance was
  // 0.0680 h against 0.0681 (noise seed 5: 0.0670 either way), every
  // smallest angle above half its input's.  6 and 8 are as close (the
  // relaxation below keeps their angles; before it, 6 left spot's at 0.02
  // degrees) but no faster: the product no longer dominates.
  int lbfgs_rank = 10;
  // LBFGS's first inverse Hessian scaled by an estimate of the curvature
  // along the last step (Ceres' approximate-eigenvalue scaling, Nocedal and
  // Wright's (6.20)) instead of the identity: the steps stop at their
  // iteration cap either way, and mostly end closer (tools/denoise_benchmark
  // at 0.1-0.3 h and isotropic noise: 15 of 32 rows closer, 5 farther; the
  // torus at isotropic noise 0.093 -> 0.079 h, the double torus 0.048 ->
  // 0.046, camel-head 0.077 -> 0.079; one row below half its input's
  // smallest angle instead of three).  The restoration's flow along the
  // normals keeps the identity (its benchmark: the bunny 0.399 -> 0.419 h
  // with the scaling).
  bool lbfgs_eigenvalue_scaling = true;
  // Face orientation.  W sees circles, and a thin triangle whose apex
  // crosses the line of its base is a smooth move for circles: camel-head
  // (0.2 h noise) came out with 252 faces turned against the truth's
  // normals, against 69 in the noisy input and 18 after Taubin.  So a face
  // whose projected area on its reference normal (the mean of its corners'
  // normals of the noisy input, smoothed by `reference_smoothing` rounds of
  // averaging over the triangles) falls below orientation_floor of its
  // area pays orientation_weight (floor - projected / area)^2.  Measured
  // (tools/denoise_benchmark, 0.2 h): camel-head 32 such faces, its
  // distance to the truth 0.097 h against 0.098 h, and every mesh's
  // smallest angle at least half its input's (the elephant 4.2 degrees,
  // 2.4 without the term, against 5.0 in the input).  A floor of 0.3 left
  // camel-head 20 but the torus 6.9 degrees (input 15.3), 0.2 left 40 and
  // the elephant 2.3.  With the flips and the relaxation (below), 0.35
  // instead of 0.25 turns camel-head's 15 faces at 0.2 h into 8 (and
  // 29 / 35 into 19 / 20 with noise seeds 5 and 7), all 32 rows of the
  // benchmark 133 into 85, at a mean distance of 0.0681 h against 0.0678,
  // every smallest angle still above half its input's; 0.4 leaves 76 at
  // 0.0683.  0 switches it off.
  double orientation_weight = 100;
  double orientation_floor = 0.35;
  int reference_smoothing = 10;
  // The flow's triangles (DenoiseOverFreeRegion only; the output keeps the
  // input's, and the orientation term above guards those).  W on a fine
  // mesh of a smooth surface is mostly the triangulation's: each edge that
  // is not Delaunay adds about 2 (alpha + alpha' - pi) (edge_flips.h), and
  // the flow lowers that part first by moving vertices, off the surface
  // (the clean double torus has W = 1388, the default's result 505).  So
  // the flow runs on the mesh's triangles with every free edge flipped
  // whose opposite angles exceed pi by more than flip_tolerance radians,
  // judged on a copy smoothed along the normals by flip_smoothing Taubin
  // rounds (so that the noise does not decide).
  bool flip_edges = true;
  double flip_tolerance = 0.3;
  int flip_smoothing = 10;
  // Where the result has a triangle at a free vertex below
  // kSoundAngleFraction of the input's smallest angle there, this many
  // steps of tangential relaxation (RelaxTangentially, step 0.5) follow,
  // before the volume is restored; 0: never.  Of the benchmark's 32 rows
  // only the torus at 0.3 h noise needs it: 3.00 degrees (input 13.02)
  // becomes 13.8, and 0.072 h from the truth 0.071.
  int relaxation_steps = 10;
  // Steps of tangential relaxation of the input before anything else
  // (DenoiseOverFreeRegion only; the enclosed volume stays the input's):
  // noise with a part in the tangent planes (isotropic noise, or a
  // scanner's along its rays) leaves the triangles ragged, and W, which
  // sees circles, pulls on them.  Measured (tools/denoise_benchmark
  // --scales=0 --input_relaxation=3; docs/restoration.md): at isotropic
  // noise of 0.2 h the double torus 0.071 -> 0.048 h, the torus 0.079 ->
  // 0.053, spot 0.085 -> 0.065, camel-head 0.096 -> 0.075 and the icosphere
  // 0.034 -> 0.018, but along the normals (where the layout is the
  // truth's) the torus 0.038 -> 0.057 and bob_small 0.097 -> 0.114; so 0
  // by default.  The CLI's --relax_input.
  int input_relaxation_steps = 0;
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
  int capped_steps = 0;   // steps whose solve reached max_iterations
  int flipped_edges = 0;  // DenoiseOptions::flip_edges
  bool relaxed_tangentially = false;  // DenoiseOptions::relaxation_steps
};

// The standard deviation of independent noise along the normals, estimated
// robustly from the mesh alone (the median of second differences of the
// vertices' offsets from their rings, scaled to the deviation), over the
// vertices marked in `sampled` (all if empty).
double EstimateNormalNoise(const Eigen::Matrix3Xd& positions,
                           const Eigen::Matrix3Xi& triangles,
                           const std::vector<char>& sampled = {});

// True when `options` can be used; otherwise false with the reason.
bool ValidateDenoiseOptions(const DenoiseOptions& options, std::string* why);

// Denoises `positions` in place; vertices with fixed[v] != 0 stay.  The
// energy must have been built on a mesh with the same vertices; its
// triangles may be other than `triangles` (the flow's, flipped), which are
// the output's: the median edge, the normals, the faces kept from turning
// and the enclosed volume are theirs.  DenoiseOptions::flip_edges is
// DenoiseOverFreeRegion's.
DenoiseSummary Denoise(const WillmoreEnergy& energy,
                       const Eigen::Matrix3Xi& triangles,
                       const std::vector<char>& fixed,
                       const DenoiseOptions& options,
                       const StoppingRules& rules, Eigen::Matrix3Xd* positions);

// The whole denoising of `mesh` at `positions`, as the `denoise` command
// runs it: Denoise on the flow's triangles (DenoiseOptions::flip_edges),
// over the region the free vertices touch alone when that is exact
// (solve_region.h), so that a selection costs what its region costs, and
// the enclosed volume held on the mesh's own triangles.  `energy` is the
// whole mesh's, built with `energy_options`; the summary's first and last
// W are its, the trace's the flow's.
DenoiseSummary DenoiseOverFreeRegion(const TriangleMesh& mesh,
                                     const WillmoreEnergy& energy,
                                     const EnergyOptions& energy_options,
                                     const std::vector<char>& fixed,
                                     const DenoiseOptions& options,
                                     const StoppingRules& rules,
                                     Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_DENOISE_H_
