// Writes files so that a failure never leaves a half-written one behind,
// and reads them whole.
#ifndef WILLMORE_ATOMIC_FILE_H_
#define WILLMORE_ATOMIC_FILE_H_

#include <cstddef>
#include <string>
#include <string_view>

namespace willmore {

// Writes `contents` to a temporary file in the folder of `path`, flushes it
// to disk and renames it over `path`.  Throws std::runtime_error naming
// `path` if any step fails; the temporary file is removed in that case and
// `path` is left as it was.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Reads a whole file; throws InputError naming `path` when it cannot.
std::string ReadWholeFile(const std::string& path);

// A whole file's bytes, read-only, for as long as the object lives: mapped
// from the page cache when it is a regular file, read (ReadWholeFile)
// otherwise.  Reading an 84 MB OBJ into a string took 0.3-0.4 s, all of it
// in faulting in and filling the fresh buffer; the mapping takes a few
// milliseconds.  Throws InputError like ReadWholeFile.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view contents() const {
    return mapped_ != nullptr ? std::string_view(mapped_, size_)
                              : std::string_view(read_);
  }

 private:
  const char* mapped_ = nullptr;
  size_t size_ = 0;
  std::string read_;  // when the file could not be mapped
};

}  // namespace willmore

#endif  // WILLMORE_ATOMIC_FILE_H_
