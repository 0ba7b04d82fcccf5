#include "willmore/mesh_measures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace willmore {

double EnclosedVolume(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t) {
  double volume = 0;
  for (int f = 0; f < t.cols(); ++f) {
    volume += x.col(t(0, f)).dot(x.col(t(1, f)).cross(x.col(t(2, f))));
  }
  return volume / 6;
}

double SurfaceArea(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& t) {
  double area = 0;
  for (int f = 0; f < t.cols(); ++f) {
    area += (x.col(t(1, f)) - x.col(t(0, f)))
                .cross(x.col(t(2, f)) - x.col(t(0, f)))
                .norm();
  }
  return area / 2;
}

double BoundingBoxDiagonal(const Eigen::Matrix3Xd& x) {
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

void MatchCentroidAndSize(const Eigen::Matrix3Xd& reference,
                          Eigen::Matrix3Xd* positions) {
  if (reference.cols() == 0 || positions->cols() != reference.cols()) return;
  const Eigen::Vector3d reference_centre = reference.rowwise().mean();
  const Eigen::Vector3d centre = positions->rowwise().mean();
  const double reference_size =
      (reference.colwise() - reference_centre).squaredNorm();
  const double size = (positions->colwise() - centre).squaredNorm();
  const double scale = size > 0 ? std::sqrt(reference_size / size) : 1.0;
  *positions =
      ((positions->colwise() - centre) * scale).colwise() + reference_centre;
}

EdgeLengthSummary SummarizeEdgeLengths(const Eigen::Matrix3Xd& positions,
                                       const Eigen::Matrix3Xi& triangles) {
  EdgeLengthSummary summary;
  std::vector<double> lengths;
  lengths.reserve(3 * triangles.cols());
  for (int t = 0; t < triangles.cols(); ++t) {
    for (int s = 0; s < 3; ++s) {
      lengths.push_back((positions.col(triangles(s, t)) -
                         positions.col(triangles((s + 1) % 3, t)))
                            .norm());
    }
  }
  if (lengths.empty()) return summary;
  summary.shortest = *std::min_element(lengths.begin(), lengths.end());
  auto middle = lengths.begin() + lengths.size() / 2;
  std::nth_element(lengths.begin(), middle, lengths.end());
  summary.median = *middle;
  return summary;
}

double DihedralAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d n1 = (b - a).cross(c - a);
  const Eigen::Vector3d n2 = (a - b).cross(d - b);
  return std::atan2(n1.cross(n2).norm(), n1.dot(n2));
}

namespace {

// VertexNormals, each face's normal signed at its corners by `signs` where
// it is not null.
Eigen::Matrix3Xd SignedVertexNormals(
    const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xi& triangles,
    const std::vector<std::array<double, 3>>* signs) {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, positions.cols());
  for (int f = 0; f < triangles.cols(); ++f) {
    const Eigen::Vector3d a = positions.col(triangles(0, f));
    // Twice the area times the unit normal: area weighting for free.
    const Eigen::Vector3d n = (positions.col(triangles(1, f)) - a)
                                  .cross(positions.col(triangles(2, f)) - a);
    for (int c = 0; c < 3; ++c) {
      if (signs == nullptr || (*signs)[f][c] > 0) {
        normals.col(triangles(c, f)) += n;
      } else {
        normals.col(triangles(c, f)) -= n;
      }
    }
  }
  for (int v = 0; v < normals.cols(); ++v) {
    const double length = normals.col(v).norm();
    if (length > 0) normals.col(v) /= length;
  }
  return normals;
}

}  // namespace

Eigen::Matrix3Xd VertexNormals(const Eigen::Matrix3Xd& positions,
                               const Eigen::Matrix3Xi& triangles) {
  return SignedVertexNormals(positions, triangles, nullptr);
}

Eigen::Matrix3Xd VertexNormals(
    const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xi& triangles,
    const std::vector<std::array<double, 3>>& corner_signs) {
  return SignedVertexNormals(positions, triangles, &corner_signs);
}

double SmallestTriangleAngle(const Eigen::Matrix3Xd& positions,
                             const Eigen::Matrix3Xi& triangles,
                             const std::vector<char>& fixed) {
  double smallest = M_PI;
  for (int f = 0; f < triangles.cols(); ++f) {
    if (!fixed.empty() && fixed[triangles(0, f)] && fixed[triangles(1, f)] &&
        fixed[triangles(2, f)]) {
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d p = positions.col(triangles(c, f));
      const Eigen::Vector3d u = positions.col(triangles((c + 1) % 3, f)) - p;
      const Eigen::Vector3d w = positions.col(triangles((c + 2) % 3, f)) - p;
      smallest = std::min(smallest, std::atan2(u.cross(w).norm(), u.dot(w)));
    }
  }
  return smallest;
}

}  // namespace willmore
