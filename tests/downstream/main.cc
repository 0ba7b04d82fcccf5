// Computes W of an icosahedron split twice flat through the installed
// public API and checks it against the closed form 4 pi (2^2 - 1) = 12 pi.
#include <willmore/shapes.h>
#include <willmore/willmore.h>

#include <cmath>
#include <cstdio>

int main() {
  const willmore::TriangleMesh mesh = willmore::SubdividedIcosahedron(2);
  const Eigen::MatrixXd V = mesh.positions.transpose();
  const Eigen::MatrixXi F = mesh.triangles.transpose();
  Eigen::MatrixXd gradient;
  const double W = willmore::Energy(V, F, &gradient);
  const double expected = 12 * M_PI;
  std::printf("downstream: W = %.17g (12 pi = %.17g), gradient %ld x %ld\n", W,
              expected, static_cast<long>(gradient.rows()),
              static_cast<long>(gradient.cols()));
  if (std::abs(W - expected) > 1e-12 * expected) return 1;
  if (gradient.rows() != V.rows() || gradient.cols() != 3) return 1;
  try {
    willmore::Energy(V, Eigen::MatrixXi::Constant(1, 3, 99));
    return 1;  // an index out of range must be refused
  } catch (const willmore::InputError& error) {
    std::printf("downstream: refused as expected: %s\n", error.what());
  }
  return 0;
}
