// A mesh exactly as a file states it: points and polygons, before any check.
//
// The format readers fill a PolygonSoup and nothing else; mesh_validation.h
// turns it into a TriangleMesh or explains why it cannot.  Keeping the two
// apart means every format gets the same checks and the same error messages.
#ifndef WILLMORE_POLYGON_SOUP_H_
#define WILLMORE_POLYGON_SOUP_H_

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "willmore/errors.h"

namespace willmore {

// InputError (errors.h) is thrown for every input the library refuses.
// The message is one line that starts with the file name, e.g.
// "bunny.obj: face 12 (line 57): ...".

struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;
  // Vertex indices, 0-based, in the file's order; may still be out of
  // range.  Polygon p's corners are corners[polygon_start[p]] up to
  // corners[polygon_start[p + 1]]: one flat array, so that reading a
  // million faces does not allocate a million vectors.
  std::vector<long long> corners;
  std::vector<size_t> polygon_start{0};
  // Line of the file each point and polygon came from (1-based), or 0 where
  // the format has no lines (binary files).
  std::vector<int> point_lines;
  std::vector<int> polygon_lines;
  // Scalar per-vertex properties besides the position (PLY only).
  std::map<std::string, std::vector<double>> vertex_properties;

  size_t num_polygons() const { return polygon_start.size() - 1; }
  size_t polygon_size(size_t p) const {
    return polygon_start[p + 1] - polygon_start[p];
  }
  const long long* polygon(size_t p) const {
    return corners.data() + polygon_start[p];
  }

  void AddPoint(const Eigen::Vector3d& p, int line) {
    points.push_back(p);
    point_lines.push_back(line);
  }
  // A polygon corner by corner: AddCorner for each, then EndPolygon.
  void AddCorner(long long index) { corners.push_back(index); }
  void EndPolygon(int line) {
    polygon_start.push_back(corners.size());
    polygon_lines.push_back(line);
  }
  void AddPolygon(const std::vector<long long>& polygon, int line) {
    corners.insert(corners.end(), polygon.begin(), polygon.end());
    EndPolygon(line);
  }
};

// "vertex 7 (line 12)" or "vertex 7" for the error messages.
std::string DescribeVertex(const PolygonSoup& soup, long long index);
std::string DescribeFace(const PolygonSoup& soup, long long index);

// The format readers.  Each throws InputError naming `path` on malformed
// content; none of them checks geometry or topology.
PolygonSoup ReadObj(const std::string& path, std::string_view contents);
PolygonSoup ReadOff(const std::string& path, std::string_view contents);
PolygonSoup ReadPly(const std::string& path, std::string_view contents);
PolygonSoup ReadStl(const std::string& path);

}  // namespace willmore

#endif  // WILLMORE_POLYGON_SOUP_H_
