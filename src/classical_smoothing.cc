#include "willmore/classical_smoothing.h"

#include <algorithm>
#include <cmath>

namespace willmore {
namespace {

bool IsFixed(const std::vector<char>& fixed, int v) {
  return !fixed.empty() && fixed[v];
}

// The distinct neighbours of every vertex, through the triangles' sides.
std::vector<std::vector<int>> VertexNeighbours(const Eigen::Matrix3Xi& t,
                                               int num_vertices) {
  std::vector<std::vector<int>> neighbours(num_vertices);
  for (int f = 0; f < t.cols(); ++f) {
    for (int c = 0; c < 3; ++c) {
      neighbours[t(c, f)].push_back(t((c + 1) % 3, f));
      neighbours[t(c, f)].push_back(t((c + 2) % 3, f));
    }
  }
  for (std::vector<int>& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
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

}  // namespace willmore
