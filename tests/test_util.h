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
