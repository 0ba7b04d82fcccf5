#include "willmore/linearized_operator.h"

#include <vector>

#include "willmore/corner_angle.h"
#include "willmore/diamond_angle.h"

namespace willmore {

Eigen::SparseMatrix<double> LinearizedOperator(const WillmoreEnergy& energy,
                                               const Eigen::Matrix3Xd& x) {
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> triplets;
  triplets.reserve(32 * energy.diamond_terms().size() +
                   12 * energy.corner_terms().size());
  // Row `row` gains coefficient * (x_to - x_from).
  auto add_difference = [&](int row, int to, int from, double coefficient) {
    triplets.emplace_back(row, to, coefficient);
    triplets.emplace_back(row, from, -coefficient);
  };
  DiamondAngleDerivative d;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    const std::array<int, 4>& c = term.diamond.cycle;
    const Eigen::Vector3d p[4] = {x.col(c[0]), x.col(c[1]), x.col(c[2]),
                                  x.col(c[3])};
    const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
    DiamondAngleAndDerivative(points, energy.singular_sin_threshold(), &d);
    if (d.singular) continue;
    for (int s = 0; s < 4; ++s) {
      for (int m = 0; m < 4; ++m) {
        // e_m = p_{m+1} - p_m.
        add_difference(c[s], c[(m + 1) % 4], c[m],
                       term.weight * d.coefficients(s, m));
      }
    }
  }
  CornerAngleDerivative a;
  for (const CornerTerm& term : energy.corner_terms()) {
    CornerAngleTermAndDerivative(x.col(term.apex), x.col(term.a), x.col(term.b),
                                 energy.singular_sin_threshold(), &a);
    if (a.singular) continue;
    const double w = term.weight;
    // u = x_a - x_o, w = x_b - x_o; the apex row is minus the other two.
    add_difference(term.a, term.a, term.apex, w * a.arm_a_u);
    add_difference(term.a, term.b, term.apex, w * a.arm_a_w);
    add_difference(term.b, term.a, term.apex, w * a.arm_b_u);
    add_difference(term.b, term.b, term.apex, w * a.arm_b_w);
    add_difference(term.apex, term.a, term.apex, -w * (a.arm_a_u + a.arm_b_u));
    add_difference(term.apex, term.b, term.apex, -w * (a.arm_a_w + a.arm_b_w));
  }
  const int n = energy.num_vertices();
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(triplets.begin(), triplets.end());
  return K;
}

}  // namespace willmore
