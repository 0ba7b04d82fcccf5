// Total area and enclosed volume held fixed: the Canham-Helfrich model of
// vesicles with no spontaneous curvature, which is the Willmore energy at
// fixed area and volume.
//
// A constrained critical point of W satisfies
//
//   grad W = p grad V - sigma grad A,
//
// i.e. W - p V + sigma A is stationary: p is the pressure (inside minus
// outside) and sigma the tension of the physical model.  W is invariant
// under scaling, so the Euler relation x . grad W = 0 gives, at any
// constrained critical point, 3 p V = 2 sigma A (a check that needs no
// solver).
//
// Everything here is plain Eigen on positions and triangles: the measures,
// their gradients, the projection of positions onto the constraint set and
// of a gradient onto its tangent space, and the multipliers.
#ifndef WILLMORE_SURFACE_CONSTRAINTS_H_
#define WILLMORE_SURFACE_CONSTRAINTS_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace willmore {

// The targets; an empty optional is not held.
struct SurfaceConstraints {
  std::optional<double> area;
  std::optional<double> volume;
  bool empty() const { return !area && !volume; }
};

// What a caller asks for, in the command line's terms: hold the input's
// area or volume, or prescribe them, or prescribe the reduced volume at the
// area (the input's unless `area` is set).
struct ConstraintRequest {
  bool keep_area = false;
  bool keep_volume = false;
  std::optional<double> area;
  std::optional<double> volume;
  std::optional<double> reduced_volume;
  bool empty() const {
    return !keep_area && !keep_volume && !area && !volume && !reduced_volume;
  }
};

// The targets of `request` for a mesh of area `input_area` enclosing
// `input_volume`.  Throws OptionsError (errors.h) for a non-positive area
// or volume, a reduced volume outside (0, 1], or two ways of setting the
// same measure (--keep_area with --area, a volume with a reduced volume).
SurfaceConstraints ResolveConstraints(const ConstraintRequest& request,
                                      double input_area, double input_volume);

// Why `triangles` cannot hold `constraints`, or empty when they can: a
// volume needs a closed mesh (every edge in two triangles) whose faces are
// consistently oriented, and the enclosed volume must be positive.
std::string ConstraintRefusal(const SurfaceConstraints& constraints,
                              const Eigen::Matrix3Xd& positions,
                              const Eigen::Matrix3Xi& triangles);

// ResolveConstraints at the area and volume of (positions, triangles), then
// ConstraintRefusal: what the mesh cannot hold throws InputError starting
// with `name` (a file, "(V, F)").
SurfaceConstraints ConstraintsForMesh(const ConstraintRequest& request,
                                      const Eigen::Matrix3Xd& positions,
                                      const Eigen::Matrix3Xi& triangles,
                                      const std::string& name);

// v = 6 sqrt(pi) V / A^(3/2): 1 for a round sphere, below 1 for any other
// closed surface (the isoperimetric inequality).
double ReducedVolume(double area, double volume);
// The volume of reduced volume v at area A.
double VolumeForReducedVolume(double area, double reduced_volume);

// The gradients of the total area and of the enclosed volume (the sum of
// the signed tetrahedra to the origin; outward-facing triangles count
// positive) with respect to every vertex; each returns its value.
//   d|t|/da = n x (c - b) / 2 for the triangle t = (a, b, c), n its unit
//   normal;  d vol/da = (b x c) / 6.
double AreaAndGradient(const Eigen::Matrix3Xd& positions,
                       const Eigen::Matrix3Xi& triangles,
                       Eigen::Matrix3Xd* gradient);
double VolumeAndGradient(const Eigen::Matrix3Xd& positions,
                         const Eigen::Matrix3Xi& triangles,
                         Eigen::Matrix3Xd* gradient);

// The multipliers of grad W = p grad V - sigma grad A, fitted by least
// squares over the free vertices (a constraint that is not held has 0),
// and how far grad W is from that span: |grad W - p grad V + sigma grad A|
// over |grad W| (0 at a constrained critical point; 1 when grad W is
// orthogonal to both).
struct ConstraintMultipliers {
  double pressure = 0;
  double tension = 0;
  double stationarity = 0;
};

// The measures of the result beside their targets.
struct ConstraintReport {
  SurfaceConstraints targets;
  double area = 0;
  double volume = 0;
  double reduced_volume = 0;
  // The largest |value - target| / |target| over the held ones.
  double relative_violation = 0;
  ConstraintMultipliers multipliers;
};

class ConstraintProjector {
 public:
  // `fixed` has one entry a vertex (non-zero: held); held vertices never
  // move.  The targets must be positive.
  ConstraintProjector(const Eigen::Matrix3Xi& triangles,
                      std::vector<char> fixed, SurfaceConstraints targets);

  // Moves the free vertices onto the constraint set by Gauss-Newton in the
  // span of the held measures' gradients (the shortest move to first
  // order), until every relative violation is below `tolerance`.  False,
  // with `positions` as they came, when `max_steps` damped steps do not get
  // there (Gauss-Newton converges quadratically from near the set: a solver
  // probing far-off trial points asks for few steps and fails fast).  The
  // sums' roundoff reaches 1e-14 on some meshes (a 1106-vertex UV spheroid,
  // whose line searches then failed on every trial point): 1e-13 is the
  // default.
  bool Project(Eigen::Matrix3Xd* positions, double tolerance = 1e-13,
               int max_steps = 50) const;

  // Removes from `gradient` its least-squares component in the span of the
  // held measures' gradients at `positions` (held vertices' columns are set
  // to zero), leaving the direction tangent to the constraint set; returns
  // the multipliers of that fit.
  ConstraintMultipliers ProjectGradient(const Eigen::Matrix3Xd& positions,
                                        Eigen::Matrix3Xd* gradient) const;

  // The multipliers of grad W = `gradient` at `positions`, which is left
  // as it is.
  ConstraintMultipliers Multipliers(const Eigen::Matrix3Xd& positions,
                                    const Eigen::Matrix3Xd& gradient) const;

  ConstraintReport Report(const Eigen::Matrix3Xd& positions,
                          const Eigen::Matrix3Xd& energy_gradient) const;

  const SurfaceConstraints& targets() const { return targets_; }
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }

  // The held measures' relative violations and gradients (each divided by
  // its target, so that the rows are of like size; area first, then
  // volume), free columns only (held ones zero).
  void Linearize(const Eigen::Matrix3Xd& positions, Eigen::VectorXd* residual,
                 std::vector<Eigen::Matrix3Xd>* gradients) const;

 private:
  Eigen::Matrix3Xi triangles_;
  std::vector<char> fixed_;
  SurfaceConstraints targets_;
};

}  // namespace willmore

#endif  // WILLMORE_SURFACE_CONSTRAINTS_H_
