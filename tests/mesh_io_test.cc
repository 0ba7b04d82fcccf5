#include "willmore/mesh_io.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "bad_meshes.h"
#include "test_util.h"
#include "willmore/atomic_file.h"
#include "willmore/mesh_validation.h"
#include "willmore/polygon_soup.h"
#include "willmore/shapes.h"
#include "willmore/topology.h"

namespace willmore {
namespace {

using testing::WriteText;

class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = testing::MakeTemporaryFolder(); }
  std::string Path(const std::string& name) const {
    return folder_ + "/" + name;
  }
  TriangleMesh ReadText(const std::string& name, const std::string& contents) {
    WriteText(Path(name), contents);
    return ReadMesh(Path(name));
  }
  // The message of the InputError that reading `contents` as `name` throws.
  std::string Refusal(const std::string& name, const std::string& contents) {
    WriteText(Path(name), contents);
    try {
      ReadMesh(Path(name));
    } catch (const InputError& error) {
      return error.what();
    }
    return "(accepted)";
  }
  std::vector<std::string> FilesInFolder() const {
    std::vector<std::string> names;
    DIR* dir = opendir(folder_.c_str());
    while (dirent* entry = readdir(dir)) {
      if (entry->d_name[0] != '.' || std::strlen(entry->d_name) > 2) {
        if (std::strcmp(entry->d_name, ".") &&
            std::strcmp(entry->d_name, "..")) {
          names.push_back(entry->d_name);
        }
      }
    }
    closedir(dir);
    return names;
  }
  std::string folder_;
};

const char kTetrahedronOff[] =
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 "
    "3\n";

TEST_F(MeshIoTest, ObjWithTexturesNormalsLinesAndNegativeIndices) {
  const TriangleMesh mesh = ReadText(
      "a.obj",
      "# comment\r\nmtllib x.mtl\r\nv 0.12345678901234567 0 0\r\nv 1 0 0\r\n"
      "v 0 1 0\r\nv 0 0 1\r\nvt 0 0\r\nvn 0 0 1\r\n\r\nl 1 2\r\ng group\r\n"
      "s 1\r\nf 1/1/1 3/1/1 2/1/1\r\nf 1//1 2//1 4//1\r\nf -4 -1 -2\r\n"
      "f 2/1 3/1 4/1\r\n");
  ASSERT_EQ(mesh.num_vertices(), 4);
  ASSERT_EQ(mesh.num_triangles(), 4);
  EXPECT_EQ(mesh.positions(0, 0), 0.12345678901234567);  // double precision
  EXPECT_EQ(mesh.triangles.col(2), Eigen::Vector3i(0, 3, 2));
}

// A file of several megabytes is read in two halves on two threads: the
// same mesh, with negative indices in both halves and odd white space and
// line ends in the first, and an error in the second
// half named at its line in the whole file and with its face number in the
// whole file.
TEST_F(MeshIoTest, LargeObjReadInTwoHalvesIsTheSameMesh) {
  const TriangleMesh torus = TorusOfRevolution(3, 1, 200, 400);  // 80k
  const int n = torus.num_vertices();
  // Vertices and faces interleaved in blocks, so that the split falls
  // among both: each block's faces use negative indices into the block's
  // vertices or the ones before, positive ones elsewhere.
  std::string obj;
  int written = 0, lines = 0, faces = 0;
  char line[128];
  const int block = n / 8;
  for (int b = 0; b < 8; ++b) {
    const int end = b == 7 ? n : (b + 1) * block;
    for (; written < end; ++written, ++lines) {
      const Eigen::Vector3d p = torus.positions.col(written);
      // Every 97th vertex line begins with a vertical tab and ends with a
      // lone carriage return: the reader's lines and tokens, which the
      // second half's count of the vertices before it must follow.
      const bool odd = written % 97 == 5;
      std::snprintf(line, sizeof(line), "%sv %.17g %.17g %.17g%s",
                    odd ? "\v" : "", p[0], p[1], p[2], odd ? "\r" : "\n");
      obj += line;
    }
    for (int t = 0; t < torus.num_triangles(); ++t) {
      const Eigen::Vector3i f = torus.triangles.col(t);
      // Each once: with the first block that holds all its corners.
      const int top = f.maxCoeff();
      if (top >= written || (b > 0 && top < b * block)) continue;
      std::string record = "f";
      for (int c = 0; c < 3; ++c) {
        const int v = f[c];
        const bool relative = (t + c) % 2 == 0;
        record += " " + std::to_string(relative ? v - written : v + 1);
      }
      obj += record + "\n";
      ++lines;
      ++faces;
    }
  }
  ASSERT_EQ(faces, torus.num_triangles());
  ASSERT_GT(obj.size(), size_t{4} << 20);
  WriteText(Path("big.obj"), obj);
  const TriangleMesh read = ReadMesh(Path("big.obj"));
  EXPECT_EQ(read.positions, torus.positions);
  ASSERT_EQ(read.num_triangles(), torus.num_triangles());
  // The same triangles, perhaps in another order: compare as sets.
  auto sorted = [](const Eigen::Matrix3Xi& t) {
    std::vector<std::array<int, 3>> v;
    for (int k = 0; k < t.cols(); ++k) v.push_back({t(0, k), t(1, k), t(2, k)});
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(read.triangles), sorted(torus.triangles));
  // A bad index on the file's second-to-last line.
  const size_t last = obj.rfind('\n', obj.size() - 2);
  const std::string bad =
      obj.substr(0, last + 1) + "f 1 2 x\n" + obj.substr(last + 1);
  EXPECT_EQ(Refusal("bad.obj", bad),
            Path("bad.obj") + ": line " + std::to_string(lines) +
                ": cannot read vertex index 'x' of face " +
                std::to_string(faces - 1));
}

TEST_F(MeshIoTest, OffVariants) {
  // Blank line after the counts, CRLF endings, comments, counts on the
  // header line, colours after coordinates and after faces.
  EXPECT_EQ(ReadText("a.off",
                     "OFF\r\n4 4 0\r\n\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n"
                     "3 0 2 1\r\n3 0 1 3\r\n3 0 3 2\r\n3 1 2 3\r\n")
                .num_triangles(),
            4);
  EXPECT_EQ(ReadText("b.off",
                     "OFF 4 4 0\n# c\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n"
                     "3 0 1 3\n3 0 3 2\n3 1 2 3 255 0 0\n")
                .num_triangles(),
            4);
  EXPECT_EQ(
      ReadText("c.off",
               "COFF\n4 4 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n"
               "0 0 1 1 1 1 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
          .num_vertices(),
      4);
}

// Polygons become fans from their first vertex.
TEST_F(MeshIoTest, PolygonsAreFannedFromTheirFirstVertex) {
  const TriangleMesh mesh = ReadText(
      "q.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n");
  ASSERT_EQ(mesh.num_triangles(), 3);
  EXPECT_EQ(mesh.triangles.col(0), Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.col(1), Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles.col(2), Eigen::Vector3i(0, 3, 4));
}

TEST_F(MeshIoTest, UnreferencedVerticesAreDropped) {
  const TriangleMesh mesh = ReadText(
      "u.obj", "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 5 5 5\nv 0 1 0\nf 2 3 5\n");
  ASSERT_EQ(mesh.num_vertices(), 3);
  EXPECT_EQ(mesh.positions.col(0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(mesh.triangles.col(0), Eigen::Vector3i(0, 1, 2));
}

std::string BinaryPlyTetrahedron(bool big_endian) {
  std::string out =
      std::string("ply\nformat ") +
      (big_endian ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nproperty float quality\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* data, int size) {
    std::string bytes(static_cast<const char*>(data), size);
    if (big_endian) std::reverse(bytes.begin(), bytes.end());
    out += bytes;
  };
  const double points[4][3] = {{0.1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int v = 0; v < 4; ++v) {
    for (int c = 0; c < 3; ++c) put(&points[v][c], 8);
    const float quality = static_cast<float>(v);
    put(&quality, 4);
  }
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    out += '\3';
    for (int c = 0; c < 3; ++c) put(&f[c], 4);
  }
  return out;
}

TEST_F(MeshIoTest, PlyAsciiAndBinary) {
  const TriangleMesh ascii = ReadText(
      "a.ply",
      "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 2\n"
      "0 1 0 3\n0 0 1 4\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(ascii.num_triangles(), 4);
  EXPECT_EQ(ascii.vertex_properties.at("red")[3], 4);
  for (bool big_endian : {false, true}) {
    const TriangleMesh binary =
        ReadText("b.ply", BinaryPlyTetrahedron(big_endian));
    EXPECT_EQ(binary.num_triangles(), 4);
    EXPECT_EQ(binary.positions(0, 0), 0.1);
    EXPECT_EQ(binary.vertex_properties.at("quality")[2], 2);
  }
}

TEST_F(MeshIoTest, StlAsciiAndBinaryAreWelded) {
  std::string ascii = "solid t\n";
  const float points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string binary(80, ' ');
  const uint32_t count = 4;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& f : faces) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    const float normal[3] = {0, 0, 0};
    binary.append(reinterpret_cast<const char*>(normal), 12);
    for (int c = 0; c < 3; ++c) {
      const float* p = points[f[c]];
      ascii += "vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) +
               " " + std::to_string(p[2]) + "\n";
      binary.append(reinterpret_cast<const char*>(p), 12);
    }
    ascii += "endloop\nendfacet\n";
    binary.append(2, '\0');
  }
  ascii += "endsolid t\n";
  for (const auto& [name, contents] :
       {std::pair{"a.stl", ascii}, std::pair{"b.stl", binary}}) {
    const TriangleMesh mesh = ReadText(name, contents);
    EXPECT_EQ(mesh.num_vertices(), 4) << name;
    EXPECT_EQ(mesh.num_triangles(), 4) << name;
    EXPECT_TRUE(BuildTopology(mesh).is_closed()) << name;
  }
}

TEST_F(MeshIoTest, WrittenMeshesReadBackExactly) {
  TriangleMesh mesh = Icosphere(1);
  PerturbVertices(1e-3, 5, &mesh);
  for (const char* name : {"out.obj", "out.off", "out.ply"}) {
    const Eigen::VectorXd quality =
        Eigen::VectorXd::LinSpaced(mesh.num_vertices(), 0, 1);
    WriteMesh(Path(name), mesh, {{"quality", quality}});
    const TriangleMesh back = ReadMesh(Path(name));
    EXPECT_EQ(back.positions, mesh.positions) << name;
    EXPECT_EQ(back.triangles, mesh.triangles) << name;
    if (std::string(name) == "out.ply") {
      EXPECT_EQ(back.vertex_properties.at("quality"), quality);
    }
  }
}

TEST_F(MeshIoTest, FailedWriteLeavesNothing) {
  EXPECT_THROW(WriteMesh(Path("missing/out.obj"), Icosahedron()),
               std::runtime_error);
  EXPECT_THROW(WriteMesh(Path("out.xyz"), Icosahedron()), std::runtime_error);
  WriteMesh(Path("ok.obj"), Icosahedron());
  EXPECT_EQ(FilesInFolder(), std::vector<std::string>{"ok.obj"});
}

using testing::BadInput;
using testing::Off;

class BadInputTest : public MeshIoTest,
                     public ::testing::WithParamInterface<BadInput> {};

TEST_P(BadInputTest, IsRefusedNamingFileAndElement) {
  const BadInput& bad = GetParam();
  const std::string message = Refusal(bad.file, bad.contents);
  EXPECT_EQ(message.rfind(Path(bad.file) + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(AllKinds, BadInputTest,
                         ::testing::ValuesIn(testing::BadMeshes()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return info.param.name;
                         });

TEST_F(MeshIoTest, MissingAndUnreadableFiles) {
  EXPECT_THROW(ReadMesh(Path("nothing.obj")), InputError);
  try {
    ReadMesh(Path("nothing.obj"));
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              Path("nothing.obj") + ": cannot open: No such file or directory");
  }
  EXPECT_THROW(ReadMesh(folder_ + "/"), InputError);  // a folder
  mkdir(Path("dir.off").c_str(), 0755);
  EXPECT_THROW(ReadMesh(Path("dir.off")), InputError);
}

TEST_F(MeshIoTest, RepairDropsOffendersAndReports) {
  // Fans of one and two triangles pinched at vertex 0, plus a duplicate:
  // repair keeps the larger fan.
  WriteText(Path("bow.off"),
            Off("0 0 0\n1 0 0\n0 1 0\n-1 0 0\n-1 -1 0\n0 -1 0\n",
                {"3 0 1 2", "3 0 3 4", "3 0 4 5", "3 1 2 0"}));
  MeshRepairOptions options;
  options.repair = true;
  MeshRepairReport report;
  const TriangleMesh mesh = ReadMesh(Path("bow.off"), options, &report);
  EXPECT_EQ(report.duplicate_faces, 1);
  EXPECT_EQ(mesh.num_triangles(), 2);
  EXPECT_EQ(report.removed_faces(), 2);
  EXPECT_NE(report.Summary().find("removed 2 faces"), std::string::npos);
  BuildTopology(mesh);
}

// Three fans pinched at vertex 0, of one, two and one triangles: strict
// loading counts them, and repair keeps the two-triangle fan (the largest)
// and drops the faces of the other two.
TEST_F(MeshIoTest, PinchedVertexWithThreeFans) {
  const std::string contents =
      Off("0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n-1 -2 0\n0 -1 0\n1 -1 "
          "0\n",
          {"3 0 1 2", "3 0 3 4", "3 0 4 5", "3 0 6 7"});
  EXPECT_NE(Refusal("fans.off", contents)
                .find("vertex 0 (line 3): non-manifold vertex: its faces form "
                      "3 separate fans"),
            std::string::npos);
  MeshRepairOptions options;
  options.repair = true;
  MeshRepairReport report;
  const TriangleMesh mesh = ReadMesh(Path("fans.off"), options, &report);
  EXPECT_EQ(report.non_manifold_vertex_faces, 2);
  ASSERT_EQ(mesh.num_triangles(), 2);
  // The kept faces are the file's faces 1 and 2, over file vertices 0, 3,
  // 4 and 5.
  EXPECT_EQ(mesh.file_face, (std::vector<int>{1, 2}));
  EXPECT_EQ(mesh.file_vertex, (std::vector<int>{0, 3, 4, 5}));
}

// A soup given up to the validator gives the same mesh, and is left with
// its points and lines, its polygons released.
TEST(BuildTriangleMeshTest, AGivenUpSoupGivesTheSameMesh) {
  PolygonSoup soup = ReadOff("t.off", kTetrahedronOff);
  const TriangleMesh kept = BuildTriangleMesh(soup, "t.off");
  const TriangleMesh moved = BuildTriangleMesh(std::move(soup), "t.off");
  EXPECT_EQ(moved.positions, kept.positions);
  EXPECT_EQ(moved.triangles, kept.triangles);
  EXPECT_EQ(moved.file_face, kept.file_face);
  EXPECT_EQ(soup.num_polygons(), 0u);  // NOLINT(bugprone-use-after-move)
  EXPECT_TRUE(soup.corners.empty());
  EXPECT_EQ(soup.points.size(), 4u);
  EXPECT_EQ(soup.polygon_lines.size(), 4u);
}

// A file that cannot be mapped (a pipe) is read all the same.
TEST_F(MeshIoTest, ReadsFromAPipe) {
  const std::string fifo = Path("pipe.off");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { WriteText(fifo, kTetrahedronOff); });
  const TriangleMesh mesh = ReadMesh(fifo);
  writer.join();
  EXPECT_EQ(mesh.num_vertices(), 4);
  EXPECT_EQ(mesh.num_triangles(), 4);
}

// The real meshes: every manifold one loads with the counts the shared
// folder's README states (taken by an independent script).
TEST(SharedMeshesTest, ManifoldMeshesLoadWithTheirStatedCounts) {
  const std::string folder = WILLMORE_SHARED_MESHES;
  struct stat info;
  // CI always has the shared meshes beside the project: a missing folder
  // fails there rather than skipping the test unnoticed.
  if (stat(folder.c_str(), &info) != 0) {
    if (std::getenv("CI") != nullptr) FAIL() << folder << " is absent under CI";
    GTEST_SKIP() << folder << " is absent";
  }
  struct Expected {
    const char* name;
    int vertices, faces, loops;
  };
  const Expected meshes[] = {{"cathead-jtem.obj", 131, 248, 1},
                             {"hemisphere.off", 1861, 3600, 1},
                             {"camel-head.off", 11381, 22704, 1},
                             {"mech-holes-shark.off", 5246, 10192, 4},
                             {"elephant-with-holes.off", 2798, 4463, 106},
                             {"elephant.off", 2775, 5558, 0},
                             {"fairing-cross.off", 4983, 9762, 4},
                             {"hole_capsule.off", 89, 152, 3},
                             {"stanford-bunny-zipper.obj", 34834, 69451, 5},
                             {"sphere-noisy.obj", 10242, 20480, 0},
                             {"spot.obj", 2930, 5856, 0},
                             {"torus.obj", 3840, 7680, 0},
                             {"bob_small.off", 250, 500, 0},
                             {"double-torus.obj", 3070, 6144, 0}};
  for (const Expected& e : meshes) {
    const TriangleMesh mesh = ReadMesh(folder + "/" + e.name);
    EXPECT_EQ(mesh.num_vertices(), e.vertices) << e.name;
    EXPECT_EQ(mesh.num_triangles(), e.faces) << e.name;
    EXPECT_EQ(BuildTopology(mesh).num_boundary_loops(), e.loops) << e.name;
  }
}

TEST(SharedMeshesTest, NonManifoldScanIsRefusedAndRepairable) {
  const std::string path =
      std::string(WILLMORE_SHARED_MESHES) + "/nikolov-Angel-scan.off";
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    if (std::getenv("CI") != nullptr) FAIL() << path << " is absent under CI";
    GTEST_SKIP() << path << " is absent";
  }
  try {
    ReadMesh(path);
    ADD_FAILURE() << "accepted a non-manifold scan";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("non-manifold"),
              std::string::npos);
  }
  MeshRepairOptions options;
  options.repair = true;
  MeshRepairReport report;
  const TriangleMesh mesh = ReadMesh(path, options, &report);
  EXPECT_GT(report.removed_faces(), 0);
  EXPECT_GT(mesh.num_triangles(), 30000);
  BuildTopology(mesh);
}

// The triangle of the three unit points (its first coordinate is 1.0).
TriangleMesh UnitTriangle() {
  TriangleMesh mesh;
  mesh.positions.resize(3, 3);
  mesh.positions << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.triangles.resize(3, 1);
  mesh.triangles << 0, 1, 2;
  return mesh;
}

// PLY output declares binary_little_endian and writes that order on any
// host: 1.0 as a double is 00 00 00 00 00 00 f0 3f, and 3 as the first
// face's int index list entry is 03 00 00 00.
TEST(MeshWriterTest, PlyIsWrittenLittleEndian) {
  const std::string folder = testing::MakeTemporaryFolder();
  const TriangleMesh mesh = UnitTriangle();
  WriteMesh(folder + "/t.ply", mesh);
  const std::string bytes = testing::ReadText(folder + "/t.ply");
  ASSERT_NE(bytes.find("format binary_little_endian 1.0\n"), std::string::npos);
  const size_t body = bytes.find("end_header\n") + 11;
  ASSERT_LT(body + 3 * 3 * 8 + 13, bytes.size() + 1);
  const unsigned char one[8] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};
  EXPECT_EQ(std::memcmp(bytes.data() + body, one, 8), 0);
  // The face: the count byte 3, then the indices 0, 1, 2 as 4-byte ints.
  const size_t face = body + 9 * 8;
  EXPECT_EQ(static_cast<unsigned char>(bytes[face]), 3);
  const unsigned char two[4] = {2, 0, 0, 0};
  EXPECT_EQ(std::memcmp(bytes.data() + face + 1 + 8, two, 4), 0);
  // And it reads back to the same doubles.
  EXPECT_EQ(ReadMesh(folder + "/t.ply").positions, mesh.positions);
}

// A vertex scalar of the wrong length is refused and nothing is written.
TEST(MeshWriterTest, ScalarOfTheWrongSizeIsRefused) {
  const std::string folder = testing::MakeTemporaryFolder();
  const TriangleMesh mesh = UnitTriangle();
  try {
    WriteMesh(folder + "/s.ply", mesh, {{"quality", Eigen::VectorXd::Zero(2)}});
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what())
                  .find("vertex scalar 'quality' has 2 values for 3 vertices"),
              std::string::npos)
        << error.what();
  }
  struct stat info;
  EXPECT_NE(stat((folder + "/s.ply").c_str(), &info), 0);
}

}  // namespace
}  // namespace willmore
