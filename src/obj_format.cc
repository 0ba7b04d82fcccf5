// Wavefront OBJ reader.
//
// Reads `v x y z [w]` records and `f` records whose corners may be written
// `v`, `v/vt`, `v//vn` or `v/vt/vn`, with 1-based or negative (relative)
// indices.  Texture coordinates, normals, lines (`l`), groups, materials and
// smoothing groups carry nothing the energy needs and are skipped.
#include <string>
#include <string_view>

#include "text_lines.h"
#include "willmore/polygon_soup.h"

namespace willmore {

using internal::LineReader;
using internal::ParseDouble;
using internal::ParseInteger;
using internal::Quote;
using internal::Tokenize;

PolygonSoup ReadObj(const std::string& path, const std::string& contents) {
  PolygonSoup soup;
  LineReader lines(contents);
  std::string_view line;
  while (lines.Next(&line)) {
    const std::vector<std::string_view> tokens = Tokenize(line);
    if (tokens.empty()) continue;
    const std::string where =
        path + ": line " + std::to_string(lines.line_number()) + ": ";
    if (tokens[0] == "v") {
      if (tokens.size() < 4) {
        throw InputError(where + "a vertex needs three coordinates");
      }
      Eigen::Vector3d p;
      for (int c = 0; c < 3; ++c) {
        if (!ParseDouble(tokens[1 + c], &p[c])) {
          throw InputError(where + "cannot read coordinate " +
                           Quote(tokens[1 + c]) + " of vertex " +
                           std::to_string(soup.points.size()));
        }
      }
      soup.AddPoint(p, lines.line_number());
    } else if (tokens[0] == "f") {
      if (tokens.size() < 4) {
        throw InputError(where + "face " +
                         std::to_string(soup.polygons.size()) +
                         " has fewer than three corners");
      }
      std::vector<long long> polygon;
      polygon.reserve(tokens.size() - 1);
      const long long num_points = static_cast<long long>(soup.points.size());
      for (size_t t = 1; t < tokens.size(); ++t) {
        // Only the position index before the first '/' matters here.
        const std::string_view corner =
            tokens[t].substr(0, tokens[t].find('/'));
        long long index = 0;
        if (!ParseInteger(corner, &index) || index == 0) {
          throw InputError(where + "cannot read vertex index " +
                           Quote(tokens[t]) + " of face " +
                           std::to_string(soup.polygons.size()));
        }
        // OBJ counts from 1; negative indices count back from the last
        // vertex read so far.
        polygon.push_back(index > 0 ? index - 1 : num_points + index);
      }
      soup.AddPolygon(std::move(polygon), lines.line_number());
    }
    // vt, vn, vp, l, p, o, g, s, usemtl, mtllib, ...: nothing to keep.
  }
  return soup;
}

}  // namespace willmore
