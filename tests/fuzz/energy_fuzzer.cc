// libFuzzer target: the energy, its gradient and K on arbitrary small
// meshes.
//
// Bytes become 4 to 19 vertices (coordinates from 16-bit integers, so that
// they are finite but may coincide) and up to 32 triangles.  A mesh the
// validator accepts must give a finite W, W_v, gradient and K under every
// boundary convention, and K X must reproduce the gradient.
#include <cmath>
#include <cstdint>
#include <cstring>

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
  while (at + 3 <= size && soup.polygons.size() < 32) {
    soup.AddPolygon({next() % n, next() % n, next() % n}, 0);
  }
  if (soup.polygons.empty()) return 0;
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
    const Eigen::SparseMatrix<double> K = LinearizedOperator(energy, mesh.positions);
    const Eigen::MatrixXd KX = K * mesh.positions.transpose();
    const double scale = 1 + gradient.norm() + K.norm() * mesh.positions.norm();
    if (!((KX - Eigen::MatrixXd(gradient.transpose())).norm() <= 1e-9 * scale)) {
      __builtin_trap();
    }
  }
  return 0;
}
