#include "willmore/willmore.h"

#include <string>

#include "willmore/mesh_validation.h"
#include "willmore/topology.h"

namespace willmore {

TriangleMesh MeshFromMatrices(const Eigen::MatrixXd& V,
                              const Eigen::MatrixXi& F) {
  if (V.cols() != 3 || F.cols() != 3) {
    throw InputError(
        "(V, F): V must be n x 3 and F m x 3, not " + std::to_string(V.rows()) +
        " x " + std::to_string(V.cols()) + " and " + std::to_string(F.rows()) +
        " x " + std::to_string(F.cols()));
  }
  TriangleMesh mesh;
  mesh.positions = V.transpose();
  mesh.triangles = F.transpose();
  CheckTriangleMesh(mesh, "(V, F)");
  return mesh;
}

double Energy(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
              Eigen::MatrixXd* gradient, const EnergyOptions& options) {
  const TriangleMesh mesh = MeshFromMatrices(V, F);
  const WillmoreEnergy energy(BuildTopology(mesh), options);
  Eigen::Matrix3Xd g;
  const double W = energy.Evaluate(mesh.positions, gradient ? &g : nullptr);
  if (gradient) *gradient = g.transpose();
  return W;
}

}  // namespace willmore
