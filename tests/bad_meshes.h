// Broken meshes, one of each kind the loader must refuse, shared by the
// library's tests and the executable's.
#ifndef WILLMORE_TESTS_BAD_MESHES_H_
#define WILLMORE_TESTS_BAD_MESHES_H_

#include <ostream>
#include <string>
#include <vector>

namespace willmore {
namespace testing {

struct BadInput {
  const char* name;
  const char* file;
  std::string contents;
  const char* expected;  // part of the message after the file name
};

inline void PrintTo(const BadInput& bad, std::ostream* out) {
  *out << bad.name;
}

// An OFF file from vertex lines and face lines.
std::string Off(const std::string& vertices,
                const std::vector<std::string>& faces);

const std::vector<BadInput>& BadMeshes();

}  // namespace testing
}  // namespace willmore

#endif  // WILLMORE_TESTS_BAD_MESHES_H_
