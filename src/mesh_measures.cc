#include "willmore/mesh_measures.h"

#include <Eigen/Geometry>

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

}  // namespace willmore
