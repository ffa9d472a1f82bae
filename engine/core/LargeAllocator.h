#pragma once
#include <cstddef>
#include <new>
#include <vector>

namespace td {

// Memory for big arrays (model loading: hundreds of MB). First touch of fresh memory costs a
// page fault per 4 KiB page, which on virtual machines runs at ~0.3 GB/s; blocks of 2 MiB or
// more are mapped on their own and offered to the kernel as transparent huge pages
// (MADV_HUGEPAGE; works with THP set to "madvise" or "always"), one fault per 2 MiB. Blocks
// from 64 KiB are mapped on their own too, so freeing one returns it; smaller ones come
// from malloc as usual.
void* allocateLarge(size_t bytes);
void freeLarge(void* p, size_t bytes);

// A std allocator over allocateLarge that default-initialises (no zero fill on resize: the
// loader writes every byte, and a memset would touch each page an extra time).
template <typename T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    if (n > size_t(-1) / sizeof(T)) throw std::bad_alloc();
    void* p = allocateLarge(n * sizeof(T));
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) noexcept { freeLarge(p, n * sizeof(T)); }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept { return true; }
};

template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

// Empties a vector and gives its memory back (`v = {}` keeps the capacity: it picks the
// initializer_list assignment).
template <typename V>
void releaseMemory(V& v) {
  V().swap(v);
}
using ByteBlob = LargeVector<unsigned char>;

}  // namespace td
