#include "willmore/mesh_measures.h"

#include <Eigen/Geometry>
#include <algorithm>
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

}  // namespace willmore
