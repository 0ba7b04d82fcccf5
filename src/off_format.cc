// Object File Format (OFF) reader.
//
// The header keyword may carry the usual prefixes (C, N, ST, as in "COFF");
// the columns they add after the coordinates, and colours after a face's
// indices, are ignored.  The counts may follow the keyword on its own line
// or stand on the next line, and blank lines and '#' comments may appear
// anywhere.  Each vertex and each face is one line.  Binary OFF and the
// n-dimensional variants (4OFF, nOFF) are refused.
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
using internal::TokenizeInto;

namespace {

// Next line with any tokens on it; false at the end of the text.
bool NextRecord(LineReader* lines, std::vector<std::string_view>* tokens) {
  std::string_view line;
  while (lines->Next(&line)) {
    TokenizeInto(line, tokens);
    if (!tokens->empty()) return true;
  }
  return false;
}

}  // namespace

PolygonSoup ReadOff(const std::string& path, std::string_view contents) {
  LineReader lines(contents);
  std::vector<std::string_view> tokens;
  auto where = [&]() {
    return path + ": line " + std::to_string(lines.line_number()) + ": ";
  };
  if (!NextRecord(&lines, &tokens)) {
    throw InputError(path + ": empty file");
  }
  const std::string_view keyword = tokens[0];
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") {
    throw InputError(where() + "not an OFF file (the header is " +
                     Quote(keyword) + ")");
  }
  for (char c : keyword.substr(0, keyword.size() - 3)) {
    if (c != 'C' && c != 'N' && c != 'S' && c != 'T') {
      throw InputError(where() + "the OFF variant " + Quote(keyword) +
                       " is not supported (only 3D OFF, COFF, NOFF, STOFF)");
    }
  }
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (!counts.empty() && counts[0] == "BINARY") {
    throw InputError(where() + "binary OFF is not supported");
  }
  if (counts.empty() && !NextRecord(&lines, &counts)) {
    throw InputError(where() + "the vertex and face counts are missing");
  }
  long long num_vertices = 0, num_faces = 0;
  if (counts.size() < 2 || !ParseInteger(counts[0], &num_vertices) ||
      !ParseInteger(counts[1], &num_faces) || num_vertices < 0 ||
      num_faces < 0) {
    throw InputError(where() + "cannot read the vertex and face counts");
  }
  // Guard the reservations against absurd counts in a short file.
  if (num_vertices > static_cast<long long>(contents.size()) ||
      num_faces > static_cast<long long>(contents.size())) {
    throw InputError(where() + "the counts (" + std::to_string(num_vertices) +
                     " vertices, " + std::to_string(num_faces) +
                     " faces) exceed what the file can hold");
  }

  PolygonSoup soup;
  soup.points.reserve(num_vertices);
  for (long long v = 0; v < num_vertices; ++v) {
    if (!NextRecord(&lines, &tokens)) {
      throw InputError(path + ": truncated: expected " +
                       std::to_string(num_vertices) + " vertices, found " +
                       std::to_string(v));
    }
    Eigen::Vector3d p;
    if (tokens.size() < 3) {
      throw InputError(where() + "vertex " + std::to_string(v) +
                       " needs three coordinates");
    }
    for (int c = 0; c < 3; ++c) {
      if (!ParseDouble(tokens[c], &p[c])) {
        throw InputError(where() + "cannot read coordinate " +
                         Quote(tokens[c]) + " of vertex " + std::to_string(v));
      }
    }
    soup.AddPoint(p, lines.line_number());
  }
  soup.polygon_start.reserve(num_faces + 1);
  soup.corners.reserve(3 * num_faces);
  for (long long f = 0; f < num_faces; ++f) {
    if (!NextRecord(&lines, &tokens)) {
      throw InputError(path + ": truncated: expected " +
                       std::to_string(num_faces) + " faces, found " +
                       std::to_string(f));
    }
    long long corners = 0;
    // Compare without forming corners + 1, which overflows for huge counts.
    if (!ParseInteger(tokens[0], &corners) || corners < 3 ||
        corners > static_cast<long long>(tokens.size()) - 1) {
      throw InputError(where() + "face " + std::to_string(f) +
                       " must list at least three vertex indices after its "
                       "corner count");
    }
    for (long long c = 0; c < corners; ++c) {
      long long index = 0;
      if (!ParseInteger(tokens[1 + c], &index)) {
        throw InputError(where() + "cannot read vertex index " +
                         Quote(tokens[1 + c]) + " of face " +
                         std::to_string(f));
      }
      soup.AddCorner(index);
    }
    soup.EndPolygon(lines.line_number());
  }
  return soup;
}

}  // namespace willmore
