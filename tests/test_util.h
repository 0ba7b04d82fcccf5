// Helpers shared by the tests: finite differences and mesh surgery.
#ifndef WILLMORE_TESTS_TEST_UTIL_H_
#define WILLMORE_TESTS_TEST_UTIL_H_

#include <Eigen/Core>
#include <functional>
#include <string>

#include "willmore/mesh.h"
#include "willmore/topology.h"

namespace willmore {
namespace testing {

// Central differences of f at x with step h in every coordinate.
Eigen::VectorXd CentralDifferences(
    const std::function<double(const Eigen::VectorXd&)>& f,
    const Eigen::VectorXd& x, double h);

// Closes every boundary loop with one cone vertex at `apex`.
TriangleMesh CloseLoopsWithVertex(const TriangleMesh& mesh,
                                  const Eigen::Vector3d& apex);

// A hole cut through a vertex, as in elephant-with-holes.off: the unit
// icosphere of `levels` subdivisions without two disks of triangles (of
// radius `lobe_radius`) that touch at one vertex p from opposite sides of
// its fan.  The cut leaves p as two coincident copies, each with the
// triangles on one side, and the hole as one loop through both; *copy is
// the second copy's index, *kept the first's (p's own).
TriangleMesh SphereWithBowtieHole(int levels, double lobe_radius, int* kept,
                                  int* copy);

// The first boundary loop with `edges` edges, or -1.
int LoopWithEdges(const MeshTopology& topology, int edges);

// A fresh empty folder under the test temporary directory.
std::string MakeTemporaryFolder();

// Writes `contents` to `path` (test fixtures), and reads a whole file back.
void WriteText(const std::string& path, const std::string& contents);
std::string ReadText(const std::string& path);

}  // namespace testing
}  // namespace willmore

#endif  // WILLMORE_TESTS_TEST_UTIL_H_
