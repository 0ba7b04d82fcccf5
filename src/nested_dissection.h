// A fill-reducing elimination order for the trust region's normal equations.
//
// Ceres 2.1 orders SPARSE_NORMAL_CHOLESKY by approximate minimum degree
// (AMD) on the Jacobian's block structure, and hands CHOLMOD that order.  On
// a surface mesh AMD leaves a large fill (the noisy 40,962-vertex sphere's
// chord Jacobian: 6.5e7 nonzeros in L, 1.2e11 flops a factorisation; the
// timings are in docs/solvers.md).  Nested dissection (George 1973) is
// the order of choice for graphs that come from a two-dimensional domain: cut
// the vertices in two by a small separator, order each half recursively, and
// the separator last, so that eliminating one half never fills into the
// other.
//
// The cut here is geometric (Heath and Raghavan's coordinate bisection): the
// median plane across the axis of largest spread; the separator is the
// vertices on one side with a neighbour on the other.  It needs no graph
// partitioner (METIS is not among the project's dependencies) and on a mesh
// whose vertices are spread over its surface it finds separators of order
// sqrt(n).
#ifndef WILLMORE_NESTED_DISSECTION_H_
#define WILLMORE_NESTED_DISSECTION_H_

#include <Eigen/Core>
#include <vector>

#include "willmore/willmore_energy.h"

namespace willmore {

// The vertices in `vertices` in nested-dissection order, for the graph G
// whose edges join every two vertices of one energy term (a diamond or a
// corner term), raised to the power `graph_power`:
//   1: G itself, the pattern of J^T J for the per-term residuals
//      (willmore_problem.h) and of K;
//   2: vertices at most two edges of G apart, the pattern of K^T K, J^T J
//      for the gradient equations (gradient_equations.h).
// A separator of G^p is p layers of G thick.  Parts of at most `leaf_size`
// vertices keep their given order.
// The same order cut into its parts (the leaves and the separators, in
// elimination order), for a solver that orders within each part itself:
// Ceres takes them as groups of a ParameterBlockOrdering and orders each
// group by constrained minimum degree.
std::vector<std::vector<int>> NestedDissectionParts(
    const WillmoreEnergy& energy, const Eigen::Matrix3Xd& positions,
    const std::vector<int>& vertices, int graph_power = 1, int leaf_size = 64);

std::vector<int> NestedDissectionOrder(const WillmoreEnergy& energy,
                                       const Eigen::Matrix3Xd& positions,
                                       const std::vector<int>& vertices,
                                       int graph_power = 1, int leaf_size = 64);

}  // namespace willmore

#endif  // WILLMORE_NESTED_DISSECTION_H_
