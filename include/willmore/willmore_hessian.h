// The exact Hessian of the discrete Willmore energy.
//
// W = sum_terms weight * angle - 2 pi (counted slots) (willmore_energy.h),
// so its Hessian is the weighted sum of the terms' Hessians: a diamond's
// beta couples its four points (12 x 12), a free-boundary corner term
// (beta2, beta3) its apex and two arms (9 x 9).  The paper derives the
// gradient (Equation (1)) and its linearisation K with frozen coefficients;
// the Hessian adds what freezing drops, the derivatives of those
// coefficients:
//
//   d grad_{p_s} beta / d p_t = sum_m C(s, m) d e_m / d p_t
//                             + sum_m e_m (d C(s, m) / d p_t)^T,
//
// whose first part is K's block times the 3 x 3 identity.  Both parts come
// at once from forward-mode dual numbers carried through Equation (1)
// itself (src/forward_dual.h): exact to roundoff, no step size.  Nine slots
// suffice: beta is translation-invariant, so the rows and columns of the
// fourth point are minus the sums of the other three.  Assembly runs at
// about 0.27 M diamonds a second on one core (energy_benchmark's
// BM_Hessian), some twenty times the cost of the gradient.  Where
// |sin beta| < the singular threshold the gradient is taken as zero, and so
// is the Hessian.
//
// The Hessian is assembled over a set of variable vertices as a symmetric
// block-sparse matrix of 3 x 3 blocks (its pattern is TermNeighbourhoods');
// variables are ordered vertex by vertex, x y z.
//
// Null space.  W is invariant under Moebius transformations, so at a
// critical point H annihilates their generators (MoebiusFields): the three
// translations, three rotations, the scaling and the three special
// conformal fields.  At W = 0 (every vertex on one sphere, Delaunay) W is
// also unchanged by sliding the vertices along that sphere, and H is
// singular in those directions too.
#ifndef WILLMORE_WILLMORE_HESSIAN_H_
#define WILLMORE_WILLMORE_HESSIAN_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

// The Hessian of beta for the diamond cycle p0 p1 p2 p3 = (k, j, l, i), in
// the order (p0 x y z, p1 x y z, p2 ..., p3 ...); false, with a zero matrix,
// for a singular diamond.  Within kink_radius > 0 of a cone point, the
// Hessian of the smoothed h_r(beta) (diamond_angle.h), never singular.
bool DiamondAngleHessian(const Eigen::Vector3d* const p[4],
                         double singular_sin_threshold,
                         Eigen::Matrix<double, 12, 12>* hessian,
                         double kink_radius = 0);

// The Hessian of a corner term pi - theta (corner_angle.h) in the order
// (apex, a, b); false, with a zero matrix, where sin theta is below the
// threshold.
bool CornerAngleTermHessian(const Eigen::Vector3d& apex,
                            const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            double singular_sin_threshold,
                            Eigen::Matrix<double, 9, 9>* hessian);

// The Hessians of a triangle's area |(b - a) x (c - a)| / 2 and of its
// signed volume a . (b x c) / 6 (the tetrahedron to the origin, whose sum
// over a closed mesh is the enclosed volume), in the order (a, b, c).
void TriangleAreaHessian(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c,
                         Eigen::Matrix<double, 9, 9>* hessian);
void TriangleVolumeHessian(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c,
                           Eigen::Matrix<double, 9, 9>* hessian);

// The Hessian of W over the variable vertices, as 3 x 3 blocks.
class WillmoreHessian {
 public:
  // All vertices are variables.  `energy` must outlive the Hessian, which
  // reads its terms at every Evaluate.
  explicit WillmoreHessian(const WillmoreEnergy& energy);
  // variable_of_vertex[v] is v's index among the variables, or -1 for a
  // held vertex (whose position is data).
  WillmoreHessian(const WillmoreEnergy& energy,
                  std::vector<int> variable_of_vertex);

  // Assembles the Hessian at `positions` (3 x num_vertices).  With
  // `num_threads` > 1, the terms are split between threads that each fill a
  // copy of the blocks, summed in a fixed order: bit-identical for a given
  // count.
  void Evaluate(const Eigen::Matrix3Xd& positions, int num_threads = 1);

  // Adds area_weight times the Hessian of the total area of `triangles`
  // and volume_weight times that of the enclosed volume: the Hessian of
  // the Lagrangian W + sigma A - p V under area and volume constraints
  // (surface_constraints.h).  Every triangle's vertex pairs must share a
  // diamond (true of a closed mesh).
  void AddMeasureHessians(const Eigen::Matrix3Xd& positions,
                          const Eigen::Matrix3Xi& triangles, double area_weight,
                          double volume_weight);

  int num_variable_vertices() const {
    return static_cast<int>(row_start_.size()) - 1;
  }
  int size() const { return 3 * num_variable_vertices(); }
  // y = H x, x and y of size(), vertex by vertex.
  void Multiply(const Eigen::VectorXd& x, Eigen::VectorXd* y) const;
  // The 3 x 3 diagonal block of variable vertex i.
  const Eigen::Matrix3d& DiagonalBlock(int i) const {
    return blocks_[diagonal_[i]];
  }
  // The whole matrix (size() x size()), for tests and direct solvers.
  Eigen::SparseMatrix<double> ToSparse() const;
  const std::vector<int>& variable_of_vertex() const {
    return variable_of_vertex_;
  }

 private:
  // The block of vertices (vs, vt), or -1 where either is held or the
  // pair shares no term.
  int BlockOf(int vs, int vt) const;

  const WillmoreEnergy& energy_;
  std::vector<int> variable_of_vertex_;
  // Block rows: the blocks of row i are [row_start_[i], row_start_[i + 1]),
  // with their column in column_.
  std::vector<int> row_start_, column_, diagonal_;
  std::vector<Eigen::Matrix3d> blocks_;
  // Per diamond term the block of (s, t), s and t in cycle order (16 a
  // term), per corner term that of (s, t) in (apex, a, b) order (9 a term);
  // -1 where either vertex is held.
  std::vector<int> diamond_blocks_, corner_blocks_;
};

// The ten infinitesimal Moebius transformations at `positions`, as the
// columns of a (3 num_vertices) x 10 matrix, vertex by vertex: the
// translations e_x, e_y, e_z, the rotations e_c x p, the scaling p, and the
// special conformal fields 2 <b, p> p - |p|^2 b for b = e_x, e_y, e_z
// (about `center`, which should be near the mesh for the fields to be well
// scaled).
Eigen::MatrixXd MoebiusFields(const Eigen::Matrix3Xd& positions,
                              const Eigen::Vector3d& center);

}  // namespace willmore

#endif  // WILLMORE_WILLMORE_HESSIAN_H_
