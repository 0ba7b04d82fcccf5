// Edge flips toward a Delaunay triangulation, for an energy that should see
// the surface rather than how it was triangulated.
//
// In the plane the discrete W vanishes exactly on Delaunay triangulations:
// for an interior edge with opposite angles alpha and alpha', beta =
// |pi - alpha - alpha'|, and around a vertex the sum of pi - alpha -
// alpha' over its edges telescopes to 2 pi, so W_v = 0 while every edge at
// v is Delaunay (alpha + alpha' <= pi); each edge that is not adds
// 2 (alpha + alpha' - pi).  A fine mesh of a smooth surface keeps that
// part: W of the clean double torus of the shared meshes is 1388 on its
// own triangles and 169 once flipped to Delaunay, camel-head's 11519 and
// 1611.  A flow that lowers W lowers that part first, by moving vertices
// (docs/restoration.md, "Denoising").
//
// A flip replaces the diagonal (a, b) of the quadrilateral of its two
// triangles (a, b, k) and (b, a, l) by (k, l).  Vertices keep their
// numbers and positions; only the triangles change.
#ifndef WILLMORE_EDGE_FLIPS_H_
#define WILLMORE_EDGE_FLIPS_H_

#include <Eigen/Core>
#include <vector>

namespace willmore {

struct EdgeFlipOptions {
  // Flip an edge whose opposite angles add up to more than pi + tolerance
  // (radians): a margin, so that the edges of nearly cocircular
  // quadrilaterals (the isosceles trapezoids of a torus's grid, where both
  // diagonals are equally Delaunay) stay as they are.
  double tolerance = 0.3;
  // Nor across a crease: the two triangles' normals, and the new pair's,
  // must lie within this angle (radians) of each other.
  double max_fold = 0.5;
  // An upper bound on the flips, against cycles (in space, unlike the
  // plane, flipping need not terminate): this many per edge.
  int max_flips_per_edge = 4;
};

struct EdgeFlipResult {
  Eigen::Matrix3Xi triangles;
  int flips = 0;
};

// Flips the interior edges of the oriented manifold `triangles` whose
// diamonds are not Delaunay at `positions` (EdgeFlipOptions), until none
// is left or the bound is reached.  Only edges whose four diamond vertices
// have movable[v] != 0 are flipped (all when `movable` is empty), never
// to an edge that exists already, and never so that a vertex keeps fewer
// than three edges (two on the boundary).
EdgeFlipResult FlipTowardDelaunay(const Eigen::Matrix3Xd& positions,
                                  const Eigen::Matrix3Xi& triangles,
                                  const std::vector<char>& movable = {},
                                  const EdgeFlipOptions& options = {});

}  // namespace willmore

#endif  // WILLMORE_EDGE_FLIPS_H_
