// Writes files so that a failure never leaves a half-written one behind.
#ifndef WILLMORE_ATOMIC_FILE_H_
#define WILLMORE_ATOMIC_FILE_H_

#include <string>

namespace willmore {

// Writes `contents` to a temporary file in the folder of `path`, flushes it
// to disk and renames it over `path`.  Throws std::runtime_error naming
// `path` if any step fails; the temporary file is removed in that case and
// `path` is left as it was.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Reads a whole file; throws InputError naming `path` when it cannot.
std::string ReadWholeFile(const std::string& path);

}  // namespace willmore

#endif  // WILLMORE_ATOMIC_FILE_H_
