#include "willmore/atomic_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "willmore/polygon_soup.h"

namespace willmore {

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  const size_t slash = path.find_last_of('/');
  const std::string folder =
      slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string name =
      slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.empty()) {
    throw std::runtime_error(path + ": not a file name");
  }
  struct stat info;
  if (stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    throw std::runtime_error(path + ": the folder '" + folder +
                             "' does not exist");
  }
  std::string pattern = folder + "/." + name + ".tmp.XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = mkstemp(buffer.data());
  if (fd < 0) {
    throw std::runtime_error(path + ": cannot create a file in '" + folder +
                             "': " + std::strerror(errno));
  }
  const std::string temporary(buffer.data());
  auto fail = [&](const char* step) {
    const std::string reason = std::strerror(errno);
    close(fd);
    unlink(temporary.c_str());
    throw std::runtime_error(path + ": " + step + " failed: " + reason);
  };
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n =
        write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("writing");
    }
    written += static_cast<size_t>(n);
  }
  // mkstemp creates the file 0600; give it the usual permissions.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  if (fsync(fd) != 0) fail("flushing");
  if (close(fd) != 0) {
    unlink(temporary.c_str());
    throw std::runtime_error(path +
                             ": closing failed: " + std::strerror(errno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    unlink(temporary.c_str());
    throw std::runtime_error(path + ": cannot replace the file: " + reason);
  }
}

std::string ReadWholeFile(const std::string& path) {
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    throw InputError(path + ": cannot open: " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) {
    throw InputError(path + ": cannot open: it is a folder");
  }
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  // Read straight into a string of the file's size: a stream copied
  // through an ostringstream took 0.56-0.79 s for an 84 MB OBJ (its buffer
  // grows by doubling, then str() copies it again).  A pipe or a file that
  // grows while it is read is read on to its end.
  // One byte more than a regular file's size, so that the read that finds
  // its end needs no room of its own.
  std::string contents;
  if (S_ISREG(info.st_mode))
    contents.resize(static_cast<size_t>(info.st_size) + 1);
  size_t size = 0;
  for (;;) {
    if (size == contents.size())
      contents.resize(std::max<size_t>(size * 2, 1 << 16));
    const ssize_t got =
        read(fd, contents.data() + size, contents.size() - size);
    if (got < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      close(fd);
      throw InputError(path + ": cannot read: " + why);
    }
    if (got == 0) break;
    size += static_cast<size_t>(got);
  }
  close(fd);
  contents.resize(size);
  return contents;
}

MappedFile::MappedFile(const std::string& path) {
  struct stat info;
  if (stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
      info.st_size > 0) {
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      void* address = mmap(nullptr, static_cast<size_t>(info.st_size),
                           PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      close(fd);
      if (address != MAP_FAILED) {
        mapped_ = static_cast<const char*>(address);
        size_ = static_cast<size_t>(info.st_size);
        return;
      }
    }
  }
  // Not a regular file (a pipe), empty, or not mappable: read it, which
  // also names whatever makes it unreadable.
  read_ = ReadWholeFile(path);
}

MappedFile::~MappedFile() {
  if (mapped_ != nullptr) munmap(const_cast<char*>(mapped_), size_);
}

}  // namespace willmore
