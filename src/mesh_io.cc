#include "willmore/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "willmore/atomic_file.h"
#include "willmore/polygon_soup.h"

namespace willmore {
namespace {

void AppendNumber(std::string* out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

void AppendInteger(std::string* out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

std::string FormatObj(const TriangleMesh& mesh) {
  std::string out = "# written by willmore\n";
  out.reserve(64 * (mesh.num_vertices() + mesh.num_triangles()));
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    out += "v";
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      AppendNumber(&out, mesh.positions(c, v));
    }
    out += '\n';
  }
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    out += "f";
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      AppendInteger(&out, mesh.triangles(c, f) + 1);
    }
    out += '\n';
  }
  return out;
}

std::string FormatOff(const TriangleMesh& mesh) {
  std::string out = "OFF\n";
  out.reserve(64 * (mesh.num_vertices() + mesh.num_triangles()));
  out += std::to_string(mesh.num_vertices()) + " " +
         std::to_string(mesh.num_triangles()) + " 0\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    for (int c = 0; c < 3; ++c) {
      if (c) out += ' ';
      AppendNumber(&out, mesh.positions(c, v));
    }
    out += '\n';
  }
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    out += "3";
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      AppendInteger(&out, mesh.triangles(c, f));
    }
    out += '\n';
  }
  return out;
}

// Appends `value` in little-endian byte order, the order the header
// declares, whatever the host's.
template <typename T>
void AppendBinary(std::string* out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t probe = 1;
  const bool host_is_little =
      *reinterpret_cast<const unsigned char*>(&probe) == 1;
  if (!host_is_little) std::reverse(bytes, bytes + sizeof(T));
  out->append(bytes, sizeof(T));
}

// Binary little-endian PLY with double coordinates.
std::string FormatPly(const TriangleMesh& mesh,
                      const std::map<std::string, Eigen::VectorXd>& scalars) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment written by willmore\n";
  out += "element vertex " + std::to_string(mesh.num_vertices()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  for (const auto& [name, values] : scalars) {
    if (values.size() != mesh.num_vertices()) {
      throw std::invalid_argument(
          "vertex scalar '" + name + "' has " + std::to_string(values.size()) +
          " values for " + std::to_string(mesh.num_vertices()) + " vertices");
    }
    out += "property double " + name + "\n";
  }
  out += "element face " + std::to_string(mesh.num_triangles()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    for (int c = 0; c < 3; ++c)
      AppendBinary<double>(&out, mesh.positions(c, v));
    for (const auto& entry : scalars)
      AppendBinary<double>(&out, entry.second[v]);
  }
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    AppendBinary<unsigned char>(&out, 3);
    for (int c = 0; c < 3; ++c)
      AppendBinary<int32_t>(&out, mesh.triangles(c, f));
  }
  return out;
}

}  // namespace

std::string FileExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return "";
  }
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return extension;
}

TriangleMesh ReadMesh(const std::string& path, const MeshRepairOptions& options,
                      MeshRepairReport* report) {
  const std::string extension = FileExtension(path);
  PolygonSoup soup;
  if (extension == "stl") {
    ReadWholeFile(path);  // names a missing or unreadable file clearly
    soup = ReadStl(path);
  } else if (extension == "obj" || extension == "off" || extension == "ply") {
    const MappedFile file(path);
    const std::string_view contents = file.contents();
    if (contents.empty()) throw InputError(path + ": empty file");
    if (extension == "obj") soup = ReadObj(path, contents);
    if (extension == "off") soup = ReadOff(path, contents);
    if (extension == "ply") soup = ReadPly(path, contents);
  } else {
    throw InputError(path + ": unknown mesh format '" + extension +
                     "' (expected .obj, .off, .ply or .stl)");
  }
  return BuildTriangleMesh(std::move(soup), path, options, report);
}

void WriteMesh(const std::string& path, const TriangleMesh& mesh,
               const std::map<std::string, Eigen::VectorXd>& vertex_scalars) {
  const std::string extension = FileExtension(path);
  std::string contents;
  if (extension == "obj") {
    contents = FormatObj(mesh);
  } else if (extension == "off") {
    contents = FormatOff(mesh);
  } else if (extension == "ply") {
    contents = FormatPly(mesh, vertex_scalars);
  } else {
    throw std::runtime_error(path + ": cannot write format '" + extension +
                             "' (expected .obj, .off or .ply)");
  }
  WriteFileAtomically(path, contents);
}

}  // namespace willmore
