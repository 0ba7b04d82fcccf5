#include "willmore/linearized_operator.h"

#include <vector>

#include "willmore/corner_angle.h"
#include "willmore/diamond_angle.h"

namespace willmore {

Eigen::Matrix4d DiamondOperatorBlock(const Eigen::Matrix4d& coefficients,
                                     double weight) {
  Eigen::Matrix4d block;
  for (int s = 0; s < 4; ++s) {
    for (int t = 0; t < 4; ++t) {
      block(s, t) =
          weight * (coefficients(s, (t + 3) % 4) - coefficients(s, t));
    }
  }
  return block;
}

Eigen::Matrix3d CornerOperatorBlock(const CornerAngleDerivative& d,
                                    double weight) {
  // grad_a = w (arm_a_u (x_a - x_o) + arm_a_w (x_b - x_o)), likewise grad_b,
  // and grad_o = -(grad_a + grad_b).
  Eigen::Matrix3d block;
  block.row(1) << -(d.arm_a_u + d.arm_a_w), d.arm_a_u, d.arm_a_w;
  block.row(2) << -(d.arm_b_u + d.arm_b_w), d.arm_b_u, d.arm_b_w;
  block.row(0) = -(block.row(1) + block.row(2));
  return weight * block;
}

Eigen::SparseMatrix<double> LinearizedOperator(const WillmoreEnergy& energy,
                                               const Eigen::Matrix3Xd& x) {
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> triplets;
  triplets.reserve(16 * energy.diamond_terms().size() +
                   9 * energy.corner_terms().size());
  DiamondAngleDerivative d;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    const std::array<int, 4>& c = term.diamond.cycle;
    const Eigen::Vector3d p[4] = {x.col(c[0]), x.col(c[1]), x.col(c[2]),
                                  x.col(c[3])};
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleAndDerivative(points, energy.singular_sin_threshold(), &d);
    if (d.singular) continue;
    const Eigen::Matrix4d block =
        DiamondOperatorBlock(d.coefficients, term.weight);
    for (int s = 0; s < 4; ++s) {
      for (int t = 0; t < 4; ++t)
        triplets.emplace_back(c[s], c[t], block(s, t));
    }
  }
  CornerAngleDerivative a;
  for (const CornerTerm& term : energy.corner_terms()) {
    CornerAngleTermAndDerivative(x.col(term.apex), x.col(term.a), x.col(term.b),
                                 energy.singular_sin_threshold(), &a);
    if (a.singular) continue;
    const Eigen::Matrix3d block = CornerOperatorBlock(a, term.weight);
    const int v[3] = {term.apex, term.a, term.b};
    for (int s = 0; s < 3; ++s) {
      for (int t = 0; t < 3; ++t)
        triplets.emplace_back(v[s], v[t], block(s, t));
    }
  }
  const int n = energy.num_vertices();
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(triplets.begin(), triplets.end());
  return K;
}

}  // namespace willmore
