#pragma once
// Transparent huge pages for large buffers that are written once (the film, the parser's
// object list, the built materials). A fresh 4 KB page costs a fault of 10–25 µs on the
// machines measured, where THP runs in `madvise` mode: a buffer in huge pages pays one
// fault per 2 MB instead of 512. Hints only: where they are unavailable, nothing changes.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace solidray {

inline constexpr std::size_t huge_page_size = std::size_t(2) << 20;

// Advises huge pages for the whole 2 MB pages inside [data, data + bytes).
inline void advise_huge_pages([[maybe_unused]] const void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = huge_page_size;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1), last = (begin + bytes) & ~(huge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

// A std::allocator that places allocations of 1 MB and more at a 2 MB boundary, rounded up
// to whole 2 MB pages, and advises huge pages for them — so that the buffer's first bytes,
// which a vector writes first, are in a huge page too (malloc's own blocks start anywhere).
// Smaller allocations are plain operator new.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t threshold = std::size_t(1) << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT: rebinding

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < threshold) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + huge_page_size - 1) / huge_page_size * huge_page_size;
    void* p = std::aligned_alloc(huge_page_size, rounded);
    if (!p) throw std::bad_alloc();
    advise_huge_pages(p, rounded);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < threshold)
      ::operator delete(p);
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

// Puts the C heap in transparent huge pages, for a program that is about to allocate most
// of its memory: glibc's malloc is told to add `reserve` bytes whenever it extends the heap,
// to keep freed memory instead of trimming it, to serve blocks up to 32 MB from the heap
// rather than from fresh mmaps, and to give every thread the one heap; the heap is then
// grown to at least `reserve` bytes of free space and advised as huge pages. On the 2-core
// VMs measured a 4 KB fault costs ~10 µs and a 2 MB one ~0.1–0.2 ms, so a render's ~600
// heap faults become a few dozen. What the heap needs beyond this extension comes in
// ordinary pages. Only for glibc on Linux (elsewhere nothing); call it first thing in
// main, before other threads exist. `reserve` is at most 30 MB (below the mmap threshold).
// Under AddressSanitizer, whose allocator replaces glibc's heap, it does nothing.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SOLIDRAY_ASAN 1
#endif
#endif
#if defined(__GLIBC__) && defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(SOLIDRAY_ASAN)
#define SOLIDRAY_HUGE_PAGE_HEAP 1
#endif
inline void place_heap_in_huge_pages([[maybe_unused]] std::size_t reserve = std::size_t(30) << 20) {
#if defined(SOLIDRAY_HUGE_PAGE_HEAP)
  reserve = std::min(reserve, std::size_t(30) << 20);
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest allowed threshold
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, int(reserve));
  // A block larger than the heap's free top makes malloc extend the heap by it plus the
  // pad; freed, it stays as the heap's free top (not trimmed) for what follows. (volatile:
  // a compiler may drop a malloc whose block is never used.)
  void* volatile grow = std::malloc(reserve);
  std::free(grow);
  // The main heap is one contiguous range ending at the program break, `arena` bytes long.
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::size_t heap = mallinfo2().arena;
  if (heap > 0 && heap <= top) advise_huge_pages(reinterpret_cast<const void*>(top - heap), heap);
  // The stretch below the heap's first 2 MB boundary cannot be a huge page, and malloc
  // carves new blocks from the start of its free top, which now begins there: one block
  // fills the stretch (never used, never freed; untouched, it costs address space, not
  // memory), so what is allocated next starts on the boundary.
  void* volatile probe = std::malloc(std::size_t(64) << 10);
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);
  const std::uintptr_t boundary = (at + huge_page_size - 1) & ~(huge_page_size - 1);
  if (boundary - at > (std::size_t(64) << 10)) {
    [[maybe_unused]] void* volatile plug = std::malloc(boundary - at - 64);
  }
#endif
}

}  // namespace solidray
