// Willmore surfaces among the surfaces of revolution about the z axis.
//
// A mesh of revolution is a set of rings: vertices at one height and one
// distance from the axis, spread around it at fixed angles, like the
// parallels of a torus of revolution on its grid of curvature lines.  Moving
// each ring as a whole in its meridian half-plane keeps the mesh one of
// revolution, and every quad between two parallels and two meridians an
// isosceles trapezoid, which is cocircular: its diagonal's beta stays 0.
//
// Why this is offered.  On that grid every diagonal is a cone point, where
// W has a kink, and every solver over free positions stops where it starts
// (STALLED, docs/solvers.md): any step that is not of revolution opens the
// cones at first order.  Restricted to the surfaces of revolution, W is a
// smooth function of the profile (a symmetric step keeps the cones closed;
// by the symmetry, W's gradient at a surface of revolution is itself of
// revolution).  That is how the torus of revolution reaches the Clifford
// torus (configs/clifford.flags).
//
// The profile's samples move along the profile's normal only, re-linearised
// between rounds (as restore moves along the vertex normals): left free to
// slide along the profile as well, W lowered itself below the smooth 2 pi^2
// by bunching them (W_bobenko 19.60 after 727 LBFGS iterations on the 60 x
// 180 torus, the profile 2.7% off a circle, R/r 1.36); along the normals it
// settles at 19.70 with the profile round to 0.2% and R/r 1.408.  So the
// result is critical for the normal motions of the profile; along it the
// samples stay where the rounds leave them, and W would still pay for
// bunching them, as the discrete energy does everywhere (W sees circles,
// not lengths).  Coarse grids are less kind: at 30 x 90 the tube reached
// the axis (W_bobenko 18.46); at 40 x 120 it came to 19.63 with R/r 1.398.
#ifndef WILLMORE_SURFACE_OF_REVOLUTION_H_
#define WILLMORE_SURFACE_OF_REVOLUTION_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "willmore/mesh.h"
#include "willmore/solve_summary.h"
#include "willmore/surface_constraints.h"
#include "willmore/willmore_energy.h"

namespace willmore {

struct RevolutionRings {
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();  // (x, y) of the z axis
  std::vector<int> ring_of_vertex;
  std::vector<double> angle;  // each vertex's angle about the axis
  // Each ring's distance from the axis and height.
  Eigen::Matrix2Xd profile;
  // The rings joined to each by an edge, along the profile: two, or one
  // for a ring on the axis (a pole, a single vertex), -1 where none.
  std::vector<std::array<int, 2>> neighbours;
  int num_rings() const { return static_cast<int>(profile.cols()); }
};

// The rings of a closed mesh of revolution about the vertical line through
// its vertices' centroid: vertices whose distance from the axis and height
// agree to `tolerance` times the bounding box's diagonal.  False, with the
// reason, when the mesh is not one: a ring joined to more than two others
// along the profile, or a ring off the axis with fewer than two.
bool FindRevolutionRings(const TriangleMesh& mesh, double tolerance,
                         RevolutionRings* rings, std::string* why);

// The mesh with each ring at the profile's (distance, height).
void PlaceRings(const RevolutionRings& rings, const Eigen::Matrix2Xd& profile,
                Eigen::Matrix3Xd* positions);

struct RevolutionOptions {
  // LBFGS iterations a round along the profile's normals, after which the
  // normals are taken again.
  int iterations_per_round = 100;
  // The rounds end when one lowers W by less than this, relative (and the
  // reduced volume is within reduced_volume_tolerance of its target).
  double function_tolerance = 1e-6;
  // Area and volume held: the weight k of the augmented Lagrangian
  // W + lambda (v - v0) + (k / 2) (v - v0)^2 in the reduced volume v, the
  // multiplier lambda updated after each round.
  double reduced_volume_weight = 1e4;
  double reduced_volume_tolerance = 1e-6;
};

// Minimises W over the surfaces of revolution of `rings`, from `positions`
// (which must be of revolution: PlaceRings(rings, rings.profile) of them),
// for at most rules.max_iterations LBFGS iterations in all.  With targets
// (an area, a volume or both), which W's scale invariance reduces to the
// reduced volume when both are held and to nothing otherwise, the result
// is projected onto them at the end and the report's constraints filled
// in: the multipliers (the pressure and the tension) and the stationarity
// are fitted over the profile's normal motions, the ones the rounds make.
SolveSummary MinimizeAmongSurfacesOfRevolution(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xi& triangles,
    const RevolutionRings& rings, const SurfaceConstraints& targets,
    const RevolutionOptions& options, const StoppingRules& rules,
    Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_SURFACE_OF_REVOLUTION_H_
