// The energy layer alone (willmore::energy: mesh, topology, energy; no Ceres
// or glog): W of an icosahedron split twice flat against the closed form
// 4 pi (2^2 - 1) = 12 pi, and the gradient's sum, zero by translation
// invariance.
#include <willmore/shapes.h>
#include <willmore/topology.h>
#include <willmore/willmore_energy.h>

#include <cmath>
#include <cstdio>

int main() {
  const willmore::TriangleMesh mesh = willmore::SubdividedIcosahedron(2);
  const willmore::WillmoreEnergy energy(willmore::BuildTopology(mesh),
                                        willmore::EnergyOptions());
  Eigen::Matrix3Xd gradient;
  const double W = energy.Evaluate(mesh.positions, &gradient);
  const double expected = 12 * M_PI;
  const double drift = gradient.rowwise().sum().norm();
  std::printf(
      "energy_only: W = %.17g (12 pi = %.17g), |sum of gradient| %.3g\n", W,
      expected, drift);
  return std::abs(W - expected) < 1e-12 * expected && drift < 1e-10 ? 0 : 1;
}
