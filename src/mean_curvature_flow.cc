#include "willmore/mean_curvature_flow.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

namespace willmore {

Eigen::SparseMatrix<double> CotanLaplacian(const Eigen::Matrix3Xd& x,
                                           const Eigen::Matrix3Xi& t) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(12 * t.cols());
  for (int f = 0; f < t.cols(); ++f) {
    for (int c = 0; c < 3; ++c) {
      // The angle at corner c faces the edge (a, b).
      const int o = t(c, f), a = t((c + 1) % 3, f), b = t((c + 2) % 3, f);
      const Eigen::Vector3d u = x.col(a) - x.col(o), w = x.col(b) - x.col(o);
      const double cotangent = u.dot(w) / u.cross(w).norm();
      const double weight = 0.5 * cotangent;
      entries.emplace_back(a, b, weight);
      entries.emplace_back(b, a, weight);
      entries.emplace_back(a, a, -weight);
      entries.emplace_back(b, b, -weight);
    }
  }
  Eigen::SparseMatrix<double> L(x.cols(), x.cols());
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

Eigen::VectorXd LumpedMass(const Eigen::Matrix3Xd& x,
                           const Eigen::Matrix3Xi& t) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(x.cols());
  for (int f = 0; f < t.cols(); ++f) {
    const double area = 0.5 * (x.col(t(1, f)) - x.col(t(0, f)))
                                  .cross(x.col(t(2, f)) - x.col(t(0, f)))
                                  .norm();
    for (int c = 0; c < 3; ++c) mass[t(c, f)] += area / 3;
  }
  return mass;
}

bool ImplicitMeanCurvatureStep(const Eigen::Matrix3Xi& triangles, double dt,
                               const std::vector<char>& fixed,
                               Eigen::Matrix3Xd* positions) {
  const int n = static_cast<int>(positions->cols());
  const Eigen::SparseMatrix<double> L = CotanLaplacian(*positions, triangles);
  const Eigen::VectorXd mass = LumpedMass(*positions, triangles);
  // Fixed vertices become identity rows, their values moved to the right.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs(n, 3);
  for (int v = 0; v < n; ++v)
    rhs.row(v) = mass[v] * positions->col(v).transpose();
  for (int k = 0; k < L.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
      const int r = static_cast<int>(it.row()), c = static_cast<int>(it.col());
      const bool r_fixed = !fixed.empty() && fixed[r];
      const bool c_fixed = !fixed.empty() && fixed[c];
      if (r_fixed) continue;
      const double value = -dt * it.value();
      if (c_fixed) {
        rhs.row(r) -= value * positions->col(c).transpose();
      } else {
        entries.emplace_back(r, c, value);
      }
    }
  }
  for (int v = 0; v < n; ++v) {
    const bool v_fixed = !fixed.empty() && fixed[v];
    entries.emplace_back(v, v, v_fixed ? 1.0 : mass[v]);
    if (v_fixed) rhs.row(v) = positions->col(v).transpose();
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::MatrixXd y = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !y.allFinite()) return false;
  *positions = y.transpose();
  return true;
}

}  // namespace willmore
