// Process-wide allocator settings for the programs (not the library).
#ifndef WILLMORE_CLI_ALLOCATOR_TUNING_H_
#define WILLMORE_CLI_ALLOCATOR_TUNING_H_

#include <malloc.h>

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

}  // namespace willmore

#endif  // WILLMORE_CLI_ALLOCATOR_TUNING_H_
