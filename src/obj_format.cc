// Wavefront OBJ reader.
//
// Reads `v x y z [w]` records and `f` records whose corners may be written
// `v`, `v/vt`, `v//vn` or `v/vt/vn`, with 1-based or negative (relative)
// indices.  Texture coordinates, normals, lines (`l`), groups, materials and
// smoothing groups carry nothing the energy needs and are skipped.
//
// A large file is read as two halves on two threads, split at a line end:
// each half's records are counted first (a negative index in the second
// half counts back from the vertices before it), then both are parsed and
// the second appended to the first, its line numbers moved on by the
// first's.  The result, and any error message, are those of one pass.
#include <exception>
#include <string>
#include <string_view>
#include <thread>

#include "text_lines.h"
#include "willmore/polygon_soup.h"

namespace willmore {
namespace {

using internal::IsSpace;
using internal::LineReader;
using internal::ParseDouble;
using internal::ParseInteger;
using internal::Quote;
using internal::TokenizeInto;

// Below this a file is read in one pass (a second thread costs more than it
// saves).
constexpr size_t kTwoThreadBytes = size_t{1} << 22;

struct RecordCounts {
  size_t vertices = 0, faces = 0;
};

// The `v` and `f` records of `text`, so that the arrays are allocated once
// (growing them by doubling copied and faulted in twice what they hold) and
// the second half knows how many vertices come before it.  Lines are split
// as LineReader splits them and the first token found as TokenizeInto finds
// it, so that the count is exactly what the parser reads.
RecordCounts CountRecords(std::string_view text) {
  RecordCounts counts;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = at;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    // The first token of [at, end): a run of non-space up to a '#'.
    size_t i = at;
    while (i < end && IsSpace(text[i])) ++i;
    if (i < end && (text[i] == 'v' || text[i] == 'f') &&
        (i + 1 == end || IsSpace(text[i + 1]) || text[i + 1] == '#')) {
      ++(text[i] == 'v' ? counts.vertices : counts.faces);
    }
    if (end < text.size() && text[end] == '\r') ++end;
    if (end < text.size() && text[end] == '\n') ++end;
    at = end;
  }
  return counts;
}

// One range of the file, parsed.  Line numbers are the range's own (from
// 1); an error stops the range and is kept, without its location.
struct ParsedRange {
  PolygonSoup soup;
  int lines = 0;
  int error_line = 0;
  std::string error;
};

// Parses `text`, whose file has `points_before` vertices and
// `polygons_before` faces ahead of it, into `range`, its arrays reserved
// for `reserve` records.
void ParseRange(std::string_view text, size_t points_before,
                size_t polygons_before, const RecordCounts& reserve,
                ParsedRange* range) {
  PolygonSoup& soup = range->soup;
  soup.points.reserve(reserve.vertices);
  soup.point_lines.reserve(reserve.vertices);
  soup.corners.reserve(3 * reserve.faces);
  soup.polygon_start.reserve(reserve.faces + 1);
  soup.polygon_lines.reserve(reserve.faces);
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> tokens;
  auto fail = [&](const std::string& why) {
    range->error_line = lines.line_number();
    range->error = why;
  };
  while (lines.Next(&line)) {
    TokenizeInto(line, &tokens);
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      if (tokens.size() < 4) return fail("a vertex needs three coordinates");
      Eigen::Vector3d p;
      for (int c = 0; c < 3; ++c) {
        if (!ParseDouble(tokens[1 + c], &p[c])) {
          return fail("cannot read coordinate " + Quote(tokens[1 + c]) +
                      " of vertex " +
                      std::to_string(points_before + soup.points.size()));
        }
      }
      soup.AddPoint(p, lines.line_number());
    } else if (tokens[0] == "f") {
      const size_t face = polygons_before + soup.num_polygons();
      if (tokens.size() < 4) {
        return fail("face " + std::to_string(face) +
                    " has fewer than three corners");
      }
      const long long num_points =
          static_cast<long long>(points_before + soup.points.size());
      for (size_t t = 1; t < tokens.size(); ++t) {
        // Only the position index before the first '/' matters here.
        const std::string_view corner =
            tokens[t].substr(0, tokens[t].find('/'));
        long long index = 0;
        if (!ParseInteger(corner, &index) || index == 0) {
          return fail("cannot read vertex index " + Quote(tokens[t]) +
                      " of face " + std::to_string(face));
        }
        // OBJ counts from 1; negative indices count back from the last
        // vertex read so far.
        soup.AddCorner(index > 0 ? index - 1 : num_points + index);
      }
      soup.EndPolygon(lines.line_number());
    }
    // vt, vn, vp, l, p, o, g, s, usemtl, mtllib, ...: nothing to keep.
  }
  range->lines = lines.line_number();
}

}  // namespace

PolygonSoup ReadObj(const std::string& path, std::string_view contents) {
  // Split after the line end nearest the middle; one range if there is none.
  size_t middle = contents.size();
  if (contents.size() >= kTwoThreadBytes) {
    const size_t end = contents.find('\n', contents.size() / 2);
    if (end != std::string_view::npos) middle = end + 1;
  }
  const std::string_view first = contents.substr(0, middle);
  const std::string_view second = contents.substr(middle);
  RecordCounts first_counts, second_counts;
  ParsedRange head, tail;
  if (second.empty()) {
    first_counts = CountRecords(first);
    ParseRange(first, 0, 0, first_counts, &head);
  } else {
    std::thread counting(
        [&second, &second_counts] { second_counts = CountRecords(second); });
    first_counts = CountRecords(first);
    counting.join();
    // The head's arrays hold the whole file, so that the tail is appended
    // in place.
    const RecordCounts total{first_counts.vertices + second_counts.vertices,
                             first_counts.faces + second_counts.faces};
    std::thread parsing([&] {
      ParseRange(second, first_counts.vertices, first_counts.faces,
                 second_counts, &tail);
    });
    ParseRange(first, 0, 0, total, &head);
    parsing.join();
  }
  // The first error in the file's order, at its line in the file.
  if (!head.error.empty()) {
    throw InputError(path + ": line " + std::to_string(head.error_line) + ": " +
                     head.error);
  }
  if (!tail.error.empty()) {
    throw InputError(path + ": line " +
                     std::to_string(head.lines + tail.error_line) + ": " +
                     tail.error);
  }
  PolygonSoup& soup = head.soup;
  const PolygonSoup& rest = tail.soup;
  soup.points.insert(soup.points.end(), rest.points.begin(), rest.points.end());
  for (int line : rest.point_lines)
    soup.point_lines.push_back(head.lines + line);
  const size_t corner_offset = soup.corners.size();
  soup.corners.insert(soup.corners.end(), rest.corners.begin(),
                      rest.corners.end());
  for (size_t p = 1; p < rest.polygon_start.size(); ++p)
    soup.polygon_start.push_back(corner_offset + rest.polygon_start[p]);
  for (int line : rest.polygon_lines)
    soup.polygon_lines.push_back(head.lines + line);
  return std::move(head.soup);
}

}  // namespace willmore
