#include "willmore/classical_smoothing.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "willmore/topology.h"
#include "willmore/vertex_constraints.h"

namespace willmore {
namespace {

bool IsFixed(const std::vector<char>& fixed, int v) {
  return !fixed.empty() && fixed[v];
}

void UmbrellaStep(const std::vector<std::vector<int>>& neighbours,
                  double factor, const std::vector<char>& fixed,
                  Eigen::Matrix3Xd* x) {
  const Eigen::Matrix3Xd old = *x;
  for (int v = 0; v < x->cols(); ++v) {
    if (IsFixed(fixed, v) || neighbours[v].empty()) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int w : neighbours[v]) mean += old.col(w);
    mean /= static_cast<double>(neighbours[v].size());
    x->col(v) += factor * (mean - old.col(v));
  }
}

}  // namespace

void TaubinSmooth(const Eigen::Matrix3Xi& triangles, double lambda, double mu,
                  int iterations, const std::vector<char>& fixed,
                  Eigen::Matrix3Xd* positions) {
  const auto neighbours =
      VertexNeighbours(triangles, static_cast<int>(positions->cols()));
  for (int i = 0; i < iterations; ++i) {
    UmbrellaStep(neighbours, lambda, fixed, positions);
    UmbrellaStep(neighbours, mu, fixed, positions);
  }
}

void BilateralNormalFilter(const Eigen::Matrix3Xi& t, double sigma_s,
                           int normal_iterations, int vertex_iterations,
                           const std::vector<char>& fixed,
                           Eigen::Matrix3Xd* positions) {
  Eigen::Matrix3Xd& x = *positions;
  const int num_faces = static_cast<int>(t.cols());
  const int num_vertices = static_cast<int>(x.cols());
  // Faces at each vertex, and each face's neighbourhood: the faces that
  // share a vertex with it (itself included).
  std::vector<std::vector<int>> vertex_faces(num_vertices);
  for (int f = 0; f < num_faces; ++f) {
    for (int c = 0; c < 3; ++c) vertex_faces[t(c, f)].push_back(f);
  }
  std::vector<std::vector<int>> face_neighbours(num_faces);
  for (int f = 0; f < num_faces; ++f) {
    for (int c = 0; c < 3; ++c) {
      for (int g : vertex_faces[t(c, f)]) face_neighbours[f].push_back(g);
    }
    std::sort(face_neighbours[f].begin(), face_neighbours[f].end());
    face_neighbours[f].erase(
        std::unique(face_neighbours[f].begin(), face_neighbours[f].end()),
        face_neighbours[f].end());
  }
  Eigen::Matrix3Xd centroids(3, num_faces), normals(3, num_faces);
  Eigen::VectorXd areas(num_faces);
  auto update_faces = [&] {
    for (int f = 0; f < num_faces; ++f) {
      const Eigen::Vector3d a = x.col(t(0, f)), b = x.col(t(1, f)),
                            c = x.col(t(2, f));
      centroids.col(f) = (a + b + c) / 3;
      const Eigen::Vector3d n = (b - a).cross(c - a);
      areas[f] = 0.5 * n.norm();
      normals.col(f) = areas[f] > 0 ? Eigen::Vector3d(n.normalized())
                                    : Eigen::Vector3d::Zero();
    }
  };
  update_faces();
  // sigma_c: the mean distance between the centroids of faces that share
  // an edge (pairs that share two vertices).
  double sum = 0;
  int count = 0;
  for (int f = 0; f < num_faces; ++f) {
    for (int g : face_neighbours[f]) {
      if (g <= f) continue;
      int shared = 0;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) shared += t(i, f) == t(j, g);
      }
      if (shared == 2) {
        sum += (centroids.col(f) - centroids.col(g)).norm();
        ++count;
      }
    }
  }
  const double sigma_c = count > 0 ? sum / count : 1;
  const double inverse_c = 1 / (2 * sigma_c * sigma_c);
  const double inverse_s = 1 / (2 * sigma_s * sigma_s);
  Eigen::Matrix3Xd filtered(3, num_faces);
  for (int k = 0; k < normal_iterations; ++k) {
    for (int f = 0; f < num_faces; ++f) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int g : face_neighbours[f]) {
        const double spatial =
            (centroids.col(f) - centroids.col(g)).squaredNorm() * inverse_c;
        const double range =
            (normals.col(f) - normals.col(g)).squaredNorm() * inverse_s;
        n += areas[g] * std::exp(-spatial - range) * normals.col(g);
      }
      const double length = n.norm();
      filtered.col(f) = length > 0 ? Eigen::Vector3d(n / length)
                                   : Eigen::Vector3d(normals.col(f));
    }
    normals = filtered;
  }
  for (int k = 0; k < vertex_iterations; ++k) {
    for (int f = 0; f < num_faces; ++f) {
      centroids.col(f) = (x.col(t(0, f)) + x.col(t(1, f)) + x.col(t(2, f))) / 3;
    }
    const Eigen::Matrix3Xd old = x;
    for (int v = 0; v < num_vertices; ++v) {
      if (IsFixed(fixed, v) || vertex_faces[v].empty()) continue;
      Eigen::Vector3d move = Eigen::Vector3d::Zero();
      for (int f : vertex_faces[v]) {
        move +=
            normals.col(f) * normals.col(f).dot(centroids.col(f) - old.col(v));
      }
      x.col(v) =
          old.col(v) + move / static_cast<double>(vertex_faces[v].size());
    }
  }
}

std::string ToString(LaplacianWeights weights) {
  return weights == LaplacianWeights::kCotangent ? "cotan" : "uniform";
}

bool ParseLaplacianWeights(const std::string& text, LaplacianWeights* weights) {
  if (text == "cotan") {
    *weights = LaplacianWeights::kCotangent;
  } else if (text == "uniform") {
    *weights = LaplacianWeights::kUniform;
  } else {
    return false;
  }
  return true;
}

bool BiLaplacianFair(const Eigen::Matrix3Xi& t, const std::vector<char>& fixed,
                     LaplacianWeights weights, Eigen::Matrix3Xd* positions) {
  const Eigen::Matrix3Xd& x = *positions;
  const int n = static_cast<int>(x.cols());
  // L = M^-1 S, with S symmetric (zero row sums) and M diagonal: for the
  // cotan weights S holds (1/2)(cot alpha + cot beta) and M the barycentric
  // vertex areas; for the uniform ones S is the graph Laplacian and M the
  // degrees.  Row v of L(L(x)) = 0 times M_vv is row v of S M^-1 S x = 0,
  // so the free vertices solve the same equations with the symmetric
  // matrix (S M^-1 S)_ff, which is a Gram matrix (S_:f)^T M^-1 S_:f:
  // positive definite wherever every free part touches a held vertex.
  // Its sparse LDL^T costs a fraction of the LU of the unsymmetric form
  // (the shark's 713 new vertices: 1.6 ms against 8.6 ms), and solves the
  // same equations, to roundoff.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(n);
  if (weights == LaplacianWeights::kCotangent) {
    for (int f = 0; f < t.cols(); ++f) {
      const double a = 0.5 * (x.col(t(1, f)) - x.col(t(0, f)))
                                 .cross(x.col(t(2, f)) - x.col(t(0, f)))
                                 .norm();
      for (int c = 0; c < 3; ++c) {
        mass[t(c, f)] += a / 3;
        // The angle at corner c weighs the opposite edge.
        const int p = t(c, f), q = t((c + 1) % 3, f), r = t((c + 2) % 3, f);
        const Eigen::Vector3d u = x.col(q) - x.col(p), w = x.col(r) - x.col(p);
        const double cot = u.dot(w) / std::max(u.cross(w).norm(), 1e-300);
        entries.emplace_back(q, r, 0.5 * cot);
        entries.emplace_back(r, q, 0.5 * cot);
        entries.emplace_back(q, q, -0.5 * cot);
        entries.emplace_back(r, r, -0.5 * cot);
      }
    }
  } else {
    const auto neighbours = VertexNeighbours(t, n);
    for (int v = 0; v < n; ++v) {
      mass[v] = static_cast<double>(neighbours[v].size());
      for (int u : neighbours[v]) {
        entries.emplace_back(v, u, 1.0);
        entries.emplace_back(v, v, -1.0);
      }
    }
  }
  std::vector<int> index(n, -1);
  int num_free = 0;
  for (int v = 0; v < n; ++v) {
    if (IsFixed(fixed, v)) continue;
    // A free vertex of no area (or no neighbour) has a zero row in L(L(x)).
    if (!(mass[v] > 0)) return false;
    index[v] = num_free++;
  }
  if (num_free == 0) return true;
  // A free part with no held vertex next to it is solved by any affine map
  // of itself (vertex_constraints.h): refused before the factorisation
  // could put it at the origin.  With nothing held, every part is one.
  if (fixed.empty() || FreeVerticesWithoutHeldSurroundings(t, fixed) > 0)
    return false;
  Eigen::SparseMatrix<double> S(n, n);
  S.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd inverse_mass(n);
  for (int v = 0; v < n; ++v) inverse_mass[v] = mass[v] > 0 ? 1 / mass[v] : 0;
  const Eigen::SparseMatrix<double> B = S * inverse_mass.asDiagonal() * S;
  std::vector<Eigen::Triplet<double>> system;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(num_free, 3);
  for (int k = 0; k < B.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(B, k); it; ++it) {
      const int row = index[it.row()];
      if (row < 0) continue;
      const int column = index[it.col()];
      if (column >= 0) {
        system.emplace_back(row, column, it.value());
      } else {
        rhs.row(row) -= it.value() * x.col(it.col()).transpose();
      }
    }
  }
  Eigen::SparseMatrix<double> A(num_free, num_free);
  A.setFromTriplets(system.begin(), system.end());
  Eigen::MatrixXd y;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  // LDL^T without pivoting does not fail on a numerically singular matrix
  // but leaves a pivot at roundoff.
  const bool definite =
      ldlt.info() == Eigen::Success &&
      ldlt.vectorD().minCoeff() > 1e-13 * ldlt.vectorD().cwiseAbs().maxCoeff();
  if (definite) y = ldlt.solve(rhs);
  if (!definite || !y.allFinite()) {
    // Not numerically positive definite: the LU of the same system, which
    // reports a singular one.
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    if (lu.info() != Eigen::Success) return false;
    y = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !y.allFinite()) return false;
  }
  for (int v = 0; v < n; ++v) {
    if (index[v] >= 0) positions->col(v) = y.row(index[v]).transpose();
  }
  return true;
}

}  // namespace willmore
