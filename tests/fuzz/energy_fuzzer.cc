// libFuzzer target: the energy, its gradient and K on arbitrary small
// meshes.
//
// Bytes become 4 to 19 vertices (coordinates from 16-bit integers, so that
// they are finite but may coincide) and up to 32 triangles.  A mesh the
// validator accepts must give a finite W, W_v, gradient and K under every
// boundary convention, and K X must reproduce the gradient to roundoff of
// the terms that make it up.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "willmore/corner_angle.h"
#include "willmore/linearized_operator.h"
#include "willmore/mesh_validation.h"
#include "willmore/topology.h"
#include "willmore/willmore_energy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace willmore;
  if (size < 1) return 0;
  size_t at = 0;
  auto next = [&]() -> int { return at < size ? data[at++] : 0; };
  const int n = 4 + next() % 16;
  PolygonSoup soup;
  for (int v = 0; v < n; ++v) {
    Eigen::Vector3d p;
    for (int c = 0; c < 3; ++c) {
      const int16_t raw = static_cast<int16_t>(next() | (next() << 8));
      p[c] = raw / 64.0;
    }
    soup.AddPoint(p, 0);
  }
  while (at + 3 <= size && soup.num_polygons() < 32) {
    soup.AddPolygon({next() % n, next() % n, next() % n}, 0);
  }
  if (soup.num_polygons() == 0) return 0;
  TriangleMesh mesh;
  try {
    mesh = BuildTriangleMesh(soup, "fuzz");
  } catch (const InputError&) {
    return 0;
  }
  const MeshTopology topology = BuildTopology(mesh);
  for (BoundaryMode mode : {BoundaryMode::kFixed, BoundaryMode::kFree}) {
    EnergyOptions options;
    options.boundary = mode;
    const WillmoreEnergy energy(topology, options);
    Eigen::Matrix3Xd gradient;
    const double W = energy.Evaluate(mesh.positions, &gradient);
    if (!std::isfinite(W) || !gradient.allFinite()) __builtin_trap();
    if (!energy.VertexEnergies(mesh.positions).allFinite()) __builtin_trap();
    const Eigen::SparseMatrix<double> K =
        LinearizedOperator(energy, mesh.positions);
    const Eigen::MatrixXd KX = K * mesh.positions.transpose();
    // Near folded diamonds (beta ~ pi) and nearly flat corners the gradient
    // is a small difference of terms of order 1/sin, so K X and the gradient
    // can only agree to roundoff of those terms: measure against their
    // absolute sum, diamonds and free-boundary corners alike.
    double terms = 1;
    DiamondAngleDerivative d;
    for (const DiamondTerm& term : energy.diamond_terms()) {
      Eigen::Vector3d p[4];
      for (int m = 0; m < 4; ++m)
        p[m] = mesh.positions.col(term.diamond.cycle[m]);
      const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
      DiamondAngleAndDerivative(points, energy.singular_sin_threshold(), &d);
      for (int s = 0; s < 4; ++s) {
        for (int m = 0; m < 4; ++m) {
          terms += term.weight * std::abs(d.coefficients(s, m)) *
                   ((p[(m + 1) % 4] - p[m]).norm() + mesh.positions.norm());
        }
      }
    }
    CornerAngleDerivative a;
    for (const CornerTerm& term : energy.corner_terms()) {
      const Eigen::Vector3d o = mesh.positions.col(term.apex);
      const Eigen::Vector3d u = mesh.positions.col(term.a) - o;
      const Eigen::Vector3d w = mesh.positions.col(term.b) - o;
      CornerAngleTermAndDerivative(o, mesh.positions.col(term.a),
                                   mesh.positions.col(term.b),
                                   energy.singular_sin_threshold(), &a);
      terms += term.weight *
               (std::abs(a.arm_a_u) + std::abs(a.arm_a_w) +
                std::abs(a.arm_b_u) + std::abs(a.arm_b_w)) *
               (u.norm() + w.norm() + mesh.positions.norm());
    }
    if (!((KX - Eigen::MatrixXd(gradient.transpose())).norm() <=
          1e-10 * terms)) {
      __builtin_trap();
    }
  }
  return 0;
}
