// Process-wide allocator settings for the programs (not the library).
#ifndef WILLMORE_CLI_ALLOCATOR_TUNING_H_
#define WILLMORE_CLI_ALLOCATOR_TUNING_H_

#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace willmore {

// Ceres' line search allocates fresh full-size vectors for every trial
// point.  glibc serves blocks above its mmap threshold with mmap and returns
// them on free, so every trial pays page faults for megabytes of zeroed
// memory: measured, a quarter of a line-search run on a 41k-vertex mesh
// was spent in the kernel.  Keeping large blocks on the heap for reuse
// halves such a run's time.
inline void KeepLargeAllocationsOnTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

// Transparent huge pages for the heap.  On this project's machines (virtual
// ones) a page fault costs microseconds: touching 400 MB of fresh memory
// took 1.0-1.2 s in 4 KB pages and 0.05 s in 2 MB ones, and loading a
// million-vertex mesh, which touches that much, spent a quarter of its time
// faulting.  glibc backs its heap with huge pages (where the kernel offers
// them on request) only when the tunable glibc.malloc.hugetlb=1 is set as
// the process starts, so the program starts itself again, once, with it
// set.  Not under a preloaded library (valgrind's and heaptrack's tools
// would follow the first process only), nor with WILLMORE_HUGE_PAGES=0.
inline void RestartWithHugePages(char** argv) {
  const char* choice = std::getenv("WILLMORE_HUGE_PAGES");
  if (choice != nullptr && std::strcmp(choice, "0") == 0) return;
  if (std::getenv("LD_PRELOAD") != nullptr) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb"))
    return;
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"),
               mode);
  if (mode.find("[always]") == std::string::npos &&
      mode.find("[madvise]") == std::string::npos) {
    return;  // no huge pages to be had
  }
  std::string value = "glibc.malloc.hugetlb=1";
  if (tunables != nullptr && *tunables != '\0')
    value = std::string(tunables) + ":" + value;
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Only if the restart failed: go on as we are.
}

}  // namespace willmore

#endif  // WILLMORE_CLI_ALLOCATOR_TUNING_H_
