#include "LargeAllocator.h"

#include <sys/mman.h>

#include <cstdlib>

namespace td {

namespace {
constexpr size_t kHugePage = size_t(2) << 20;
// From this size blocks are mapped on their own, so freeing one really gives it back: malloc
// keeps freed blocks of up to 32 MiB in its heap (its threshold adapts upwards), which would
// keep a loader's freed working arrays resident next to the mesh it produced.
constexpr size_t kOwnMapping = size_t(64) << 10;
// From here a block is rounded up to whole huge pages: up to half a block more resident
// memory, for one page fault per 2 MiB instead of 512.
constexpr size_t kHugeFrom = size_t(2) << 20;
size_t mappedSize(size_t bytes) {
  const size_t unit = bytes >= kHugeFrom ? kHugePage : size_t(4096);
  return (bytes + unit - 1) / unit * unit;
}
}  // namespace

void* allocateLarge(size_t bytes) {
  if (bytes < kOwnMapping) return std::malloc(bytes ? bytes : 1);
  void* p = mmap(nullptr, mappedSize(bytes), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                 -1, 0);
  if (p == MAP_FAILED) return nullptr;
#ifdef MADV_HUGEPAGE
  if (bytes >= kHugeFrom) madvise(p, mappedSize(bytes), MADV_HUGEPAGE);  // a hint only
#endif
  return p;
}

void freeLarge(void* p, size_t bytes) {
  if (!p) return;
  if (bytes < kOwnMapping) {
    std::free(p);
    return;
  }
  munmap(p, mappedSize(bytes));
}

}  // namespace td
