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
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

using internal::LineReader;
using internal::ParseDouble;
using internal::ParseInteger;
using internal::Quote;
using internal::TokenizeInto;

PolygonSoup ReadObj(const std::string& path, std::string_view contents) {
  PolygonSoup soup;
  // The records counted first, so that the arrays are allocated once:
  // growing them by doubling copied and faulted in twice what they hold.
  size_t num_vertex_lines = 0, num_face_lines = 0;
  for (size_t at = 0; at < contents.size();) {
    while (at < contents.size() && IsBlank(contents[at])) ++at;
    if (at + 1 < contents.size() && IsBlank(contents[at + 1])) {
      num_vertex_lines += contents[at] == 'v';
      num_face_lines += contents[at] == 'f';
    }
    const size_t end = contents.find('\n', at);
    at = end == std::string_view::npos ? contents.size() : end + 1;
  }
  soup.points.reserve(num_vertex_lines);
  soup.point_lines.reserve(num_vertex_lines);
  soup.corners.reserve(3 * num_face_lines);
  soup.polygon_start.reserve(num_face_lines + 1);
  soup.polygon_lines.reserve(num_face_lines);
  LineReader lines(contents);
  std::string_view line;
  std::vector<std::string_view> tokens;
  // Built only for a message: one string a line cost a sixth of reading a
  // million-vertex file.
  auto where = [&]() {
    return path + ": line " + std::to_string(lines.line_number()) + ": ";
  };
  while (lines.Next(&line)) {
    TokenizeInto(line, &tokens);
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      if (tokens.size() < 4) {
        throw InputError(where() + "a vertex needs three coordinates");
      }
      Eigen::Vector3d p;
      for (int c = 0; c < 3; ++c) {
        if (!ParseDouble(tokens[1 + c], &p[c])) {
          throw InputError(where() + "cannot read coordinate " +
                           Quote(tokens[1 + c]) + " of vertex " +
                           std::to_string(soup.points.size()));
        }
      }
      soup.AddPoint(p, lines.line_number());
    } else if (tokens[0] == "f") {
      if (tokens.size() < 4) {
        throw InputError(where() + "face " +
                         std::to_string(soup.num_polygons()) +
                         " has fewer than three corners");
      }
      const long long num_points = static_cast<long long>(soup.points.size());
      for (size_t t = 1; t < tokens.size(); ++t) {
        // Only the position index before the first '/' matters here.
        const std::string_view corner =
            tokens[t].substr(0, tokens[t].find('/'));
        long long index = 0;
        if (!ParseInteger(corner, &index) || index == 0) {
          throw InputError(where() + "cannot read vertex index " +
                           Quote(tokens[t]) + " of face " +
                           std::to_string(soup.num_polygons()));
        }
        // OBJ counts from 1; negative indices count back from the last
        // vertex read so far.
        soup.AddCorner(index > 0 ? index - 1 : num_points + index);
      }
      soup.EndPolygon(lines.line_number());
    }
    // vt, vn, vp, l, p, o, g, s, usemtl, mtllib, ...: nothing to keep.
  }
  return soup;
}

}  // namespace willmore
