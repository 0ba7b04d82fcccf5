#include "bad_meshes.h"

#include <algorithm>

namespace willmore {
namespace testing {

std::string Off(const std::string& vertices,
                const std::vector<std::string>& faces) {
  std::string out =
      "OFF\n" +
      std::to_string(std::count(vertices.begin(), vertices.end(), '\n')) + " " +
      std::to_string(faces.size()) + " 0\n" + vertices;
  for (const std::string& f : faces) out += f + "\n";
  return out;
}

const std::string kGrid = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n";

const std::vector<BadInput>& BadMeshes() {
  static const std::vector<BadInput> meshes = {
      BadInput{"Empty", "e.off", "", "empty file"},
      BadInput{"NoFaces", "n.obj", "v 0 0 0\nv 1 0 0\n", "no faces"},
      BadInput{"UnknownExtension", "x.xyz", "whatever", "unknown mesh format"},
      BadInput{"GarbageOff", "g.off", "\x7f\x45\x4c\x46\x02\x01",
               "not an OFF file"},
      BadInput{"GarbagePly", "g.ply", "\x89PNG\r\n", "not a PLY file"},
      BadInput{"GarbageObj", "g.obj", std::string("\x00\x01\xff\xfe\n\x7f", 6),
               "no faces"},
      BadInput{"GarbageStl", "g.stl", "\x01\x02\x03", "not a readable STL"},
      // Found by the fuzzers: counts and indices beyond any integer type.
      BadInput{"PlyHugeElementCount", "hc.ply",
               "ply\nformat ascii 1.0\nelement vertex 3.3e50\nend_header\n",
               "line 3: malformed element line"},
      BadInput{"PlyHugeListCount", "hl.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
               "property float y\nproperty float z\nelement face 1\n"
               "property list uchar int vertex_indices\nend_header\n"
               "0 0 0\n1 0 0\n0 1 0\n1e300 0 1 2\n",
               "face 0: bad list length"},
      BadInput{"PlyHugeIndex", "hi.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
               "property float y\nproperty float z\nelement face 1\n"
               "property list uchar double vertex_indices\nend_header\n"
               "0 0 0\n1 0 0\n0 1 0\n3 0 1 1e300\n",
               "face 0: vertex index is not an integer"},
      BadInput{"OffHugeCornerCount", "hk.off",
               "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n",
               "line 6: face 0 must list at least three vertex indices"},
      BadInput{"TruncatedOff", "t.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n",
               "truncated"},
      BadInput{"TruncatedPly", "t.ply",
               "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
               "property float x\nproperty float y\nproperty float "
               "z\nend_header\nab",
               "truncated"},
      BadInput{"BadNumber", "b.off", Off("0 0 0\n1 0 x\n0 1 0\n", {"3 0 1 2"}),
               "line 4: cannot read coordinate 'x' of vertex 1"},
      BadInput{"NaN", "nan.off", Off("0 0 0\n1 0 nan\n0 1 0\n", {"3 0 1 2"}),
               "vertex 1 (line 4): non-finite coordinate"},
      BadInput{"Infinity", "inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n",
               "vertex 2 (line 3): non-finite coordinate"},
      BadInput{"IndexOutOfRange", "r.off", Off(kGrid, {"3 0 1 2", "3 0 2 9"}),
               "face 1 (line 10): vertex index 9 is out of range"},
      BadInput{"ObjIndexZero", "z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
               "line 4: cannot read vertex index '0'"},
      BadInput{"RepeatedVertex", "rep.off", Off(kGrid, {"3 0 1 2", "3 2 3 2"}),
               "face 1 (line 10): repeats vertex 2"},
      BadInput{"ZeroLengthEdge", "zl.off",
               Off("0 0 0\n1 0 0\n1 0 0\n", {"3 0 1 2"}),
               "face 0 (line 6): zero-length edge"},
      BadInput{"ZeroArea", "za.off", Off("0 0 0\n1 0 0\n2 0 0\n", {"3 0 1 2"}),
               "face 0 (line 6): zero area"},
      BadInput{"DuplicateFace", "dup.off",
               Off(kGrid, {"3 0 1 2", "3 0 2 3", "3 1 2 0"}),
               "face 2 (line 11): duplicates face 0"},
      BadInput{"NonManifoldEdge", "nme.off",
               Off("0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n",
                   {"3 0 1 2", "3 1 0 3", "3 0 1 4"}),
               "face 2 (line 10): non-manifold edge (0, 1)"},
      BadInput{
          "NonManifoldVertex", "nmv.off",
          Off("0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n", {"3 0 1 2", "3 0 3 4"}),
          "vertex 0 (line 3): non-manifold vertex"}};
  return meshes;
}

}  // namespace testing
}  // namespace willmore
