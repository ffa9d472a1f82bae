#include "LargeAllocator.h"

#include <sys/mman.h>

#include <cstdlib>

namespace td {

namespace {
constexpr size_t kHugePage = size_t(2) << 20;
size_t roundUp(size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
}  // namespace

void* allocateLarge(size_t bytes) {
  if (bytes < kHugePage) return std::malloc(bytes ? bytes : 1);
  void* p = mmap(nullptr, roundUp(bytes), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                 -1, 0);
  if (p == MAP_FAILED) return nullptr;
#ifdef MADV_HUGEPAGE
  madvise(p, roundUp(bytes), MADV_HUGEPAGE);  // a hint: refused or unsupported is fine
#endif
  return p;
}

void freeLarge(void* p, size_t bytes) {
  if (!p) return;
  if (bytes < kHugePage) {
    std::free(p);
    return;
  }
  munmap(p, roundUp(bytes));
}

}  // namespace td
