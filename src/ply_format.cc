// Stanford PLY reader: ASCII, binary little-endian and binary big-endian.
//
// Reads the `vertex` element's x, y, z (any numeric type, double precision
// kept) and its other scalar properties, and the `face` element's
// `vertex_indices` (or `vertex_index`) list.  Other elements are skipped.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "text_lines.h"
#include "willmore/polygon_soup.h"

namespace willmore {

using internal::LineReader;
using internal::ParseDouble;
using internal::Quote;
using internal::Tokenize;

namespace {

enum class PlyType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kFloat32,
  kFloat64
};

bool ParseType(std::string_view name, PlyType* type) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},
      {"uchar", PlyType::kUint8},    {"uint8", PlyType::kUint8},
      {"short", PlyType::kInt16},    {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},
      {"int", PlyType::kInt32},      {"int32", PlyType::kInt32},
      {"uint", PlyType::kUint32},    {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32},
      {"double", PlyType::kFloat64}, {"float64", PlyType::kFloat64}};
  for (const auto& [text, value] : kNames) {
    if (name == text) {
      *type = value;
      return true;
    }
  }
  return false;
}

int SizeOf(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyEncoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

// True for a whole number in [lo, hi]; checked before any conversion to an
// integer type, which is undefined for values out of range (found by
// tests/fuzz/mesh_loader_fuzzer.cc).
bool IsWholeNumber(double value, double lo, double hi) {
  return value >= lo && value <= hi && value == std::floor(value);
}

// Reads numbers from the body, in whichever encoding the header named.
class PlyBodyReader {
 public:
  PlyBodyReader(const std::string& path, std::string_view body,
                PlyEncoding encoding, int first_line)
      : path_(path),
        body_(body),
        encoding_(encoding),
        lines_(body),
        line_offset_(first_line) {}

  double Read(PlyType type) {
    if (encoding_ == PlyEncoding::kAscii) return ReadAscii();
    return ReadBinary(type);
  }

  // Line of the current ASCII record, 0 for binary bodies.
  int line() const {
    return encoding_ == PlyEncoding::kAscii
               ? lines_.line_number() + line_offset_
               : 0;
  }

 private:
  double ReadAscii() {
    while (token_ >= tokens_.size()) {
      std::string_view text;
      if (!lines_.Next(&text)) {
        throw InputError(path_ + ": truncated: the PLY body ends early");
      }
      tokens_ = Tokenize(text, '\0');
      token_ = 0;
    }
    double value = 0;
    if (!ParseDouble(tokens_[token_], &value)) {
      throw InputError(path_ + ": line " + std::to_string(line()) +
                       ": cannot read the number " + Quote(tokens_[token_]));
    }
    ++token_;
    return value;
  }

  double ReadBinary(PlyType type) {
    const int size = SizeOf(type);
    if (position_ + size > body_.size()) {
      throw InputError(path_ + ": truncated: the PLY body ends early");
    }
    unsigned char bytes[8];
    std::memcpy(bytes, body_.data() + position_, size);
    position_ += size;
    const bool swap =
        (encoding_ == PlyEncoding::kBinaryBigEndian) == IsLittleEndianHost();
    if (swap) {
      for (int i = 0; i < size / 2; ++i)
        std::swap(bytes[i], bytes[size - 1 - i]);
    }
    switch (type) {
      case PlyType::kInt8: {
        int8_t v;
        std::memcpy(&v, bytes, 1);
        return v;
      }
      case PlyType::kUint8: {
        uint8_t v;
        std::memcpy(&v, bytes, 1);
        return v;
      }
      case PlyType::kInt16: {
        int16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case PlyType::kUint16: {
        uint16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case PlyType::kInt32: {
        int32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case PlyType::kUint32: {
        uint32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case PlyType::kFloat32: {
        float v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case PlyType::kFloat64: {
        double v;
        std::memcpy(&v, bytes, 8);
        return v;
      }
    }
    return 0;
  }

  static bool IsLittleEndianHost() {
    const uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 1;
  }

  const std::string& path_;
  std::string_view body_;
  PlyEncoding encoding_;
  size_t position_ = 0;
  LineReader lines_;
  int line_offset_;
  std::vector<std::string_view> tokens_;
  size_t token_ = 0;
};

}  // namespace

PolygonSoup ReadPly(const std::string& path, std::string_view contents) {
  LineReader lines(contents);
  std::string_view line;
  auto where = [&]() {
    return path + ": line " + std::to_string(lines.line_number()) + ": ";
  };
  if (!lines.Next(&line) ||
      Tokenize(line) != std::vector<std::string_view>{"ply"}) {
    throw InputError(path + ": not a PLY file (it does not start with 'ply')");
  }
  PlyEncoding encoding = PlyEncoding::kAscii;
  bool have_format = false;
  std::vector<PlyElement> elements;
  bool header_done = false;
  while (!header_done && lines.Next(&line)) {
    const std::vector<std::string_view> tokens = Tokenize(line, '\0');
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") {
      continue;
    }
    if (tokens[0] == "end_header") {
      header_done = true;
    } else if (tokens[0] == "format") {
      if (tokens.size() < 2)
        throw InputError(where() + "incomplete format line");
      if (tokens[1] == "ascii") {
        encoding = PlyEncoding::kAscii;
      } else if (tokens[1] == "binary_little_endian") {
        encoding = PlyEncoding::kBinaryLittleEndian;
      } else if (tokens[1] == "binary_big_endian") {
        encoding = PlyEncoding::kBinaryBigEndian;
      } else {
        throw InputError(where() + "unknown PLY format " + Quote(tokens[1]));
      }
      have_format = true;
    } else if (tokens[0] == "element") {
      PlyElement element;
      double count = -1;
      if (tokens.size() != 3 || !ParseDouble(tokens[2], &count) ||
          !IsWholeNumber(count, 0, static_cast<double>(contents.size()))) {
        throw InputError(where() + "malformed element line");
      }
      element.name = std::string(tokens[1]);
      element.count = static_cast<long long>(count);
      elements.push_back(element);
    } else if (tokens[0] == "property") {
      if (elements.empty()) {
        throw InputError(where() + "a property before any element");
      }
      PlyProperty property;
      bool ok = false;
      if (tokens.size() == 5 && tokens[1] == "list") {
        property.is_list = true;
        ok = ParseType(tokens[2], &property.count_type) &&
             ParseType(tokens[3], &property.type);
        property.name = std::string(tokens[4]);
      } else if (tokens.size() == 3) {
        ok = ParseType(tokens[1], &property.type);
        property.name = std::string(tokens[2]);
      }
      if (!ok) throw InputError(where() + "malformed property line");
      elements.back().properties.push_back(property);
    } else {
      throw InputError(where() + "unexpected header line " + Quote(tokens[0]));
    }
  }
  if (!header_done)
    throw InputError(path + ": the PLY header has no end_header");
  if (!have_format)
    throw InputError(path + ": the PLY header has no format line");

  PolygonSoup soup;
  PlyBodyReader body(path, std::string_view(contents).substr(lines.position()),
                     encoding, lines.line_number());
  bool have_vertices = false;
  for (const PlyElement& element : elements) {
    const bool is_vertex = element.name == "vertex";
    const bool is_face = element.name == "face";
    int xyz[3] = {-1, -1, -1};
    int face_list = -1;
    for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
      const PlyProperty& property = element.properties[p];
      if (is_vertex && !property.is_list) {
        if (property.name == "x") xyz[0] = p;
        if (property.name == "y") xyz[1] = p;
        if (property.name == "z") xyz[2] = p;
      }
      if (is_face && property.is_list &&
          (property.name == "vertex_indices" ||
           property.name == "vertex_index")) {
        face_list = p;
      }
    }
    if (is_vertex) {
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
        throw InputError(path + ": the vertex element lacks x, y or z");
      }
      have_vertices = true;
      for (const PlyProperty& property : element.properties) {
        if (!property.is_list && property.name != "x" && property.name != "y" &&
            property.name != "z") {
          soup.vertex_properties[property.name].reserve(element.count);
        }
      }
    }
    if (is_face && face_list < 0) {
      throw InputError(path + ": the face element has no vertex_indices list");
    }
    std::vector<long long> polygon;  // reused from face to face
    for (long long r = 0; r < element.count; ++r) {
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      polygon.clear();
      int record_line = 0;
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list) {
          const double count = body.Read(property.count_type);
          record_line = body.line();
          if (!IsWholeNumber(count, 0, 1e6)) {
            throw InputError(path + ": " + element.name + " " +
                             std::to_string(r) + ": bad list length");
          }
          for (long long i = 0; i < static_cast<long long>(count); ++i) {
            const double value = body.Read(property.type);
            if (p == face_list) {
              if (!IsWholeNumber(value, -9e15, 9e15)) {
                throw InputError(path + ": face " + std::to_string(r) +
                                 ": vertex index is not an integer");
              }
              polygon.push_back(static_cast<long long>(value));
            }
          }
          continue;
        }
        const double value = body.Read(property.type);
        record_line = body.line();
        if (!is_vertex) continue;
        if (p == xyz[0]) {
          point[0] = value;
        } else if (p == xyz[1]) {
          point[1] = value;
        } else if (p == xyz[2]) {
          point[2] = value;
        } else {
          soup.vertex_properties[property.name].push_back(value);
        }
      }
      if (is_vertex) soup.AddPoint(point, record_line);
      if (is_face) {
        if (polygon.size() < 3) {
          throw InputError(path + ": face " + std::to_string(r) +
                           " has fewer than three corners");
        }
        soup.AddPolygon(polygon, record_line);
      }
    }
  }
  if (!have_vertices)
    throw InputError(path + ": the PLY file has no vertex element");
  return soup;
}

}  // namespace willmore
