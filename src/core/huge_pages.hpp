#pragma once
// Transparent huge pages for large buffers that are written once (the film, the parser's
// object list, the built materials). A fresh 4 KB page costs a fault of 10–25 µs on the
// machines measured, where THP runs in `madvise` mode: a buffer in huge pages pays one
// fault per 2 MB instead of 512. Hints only: where they are unavailable, nothing changes.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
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
//
// With HeadBytes > 0 (a multiple of alignof(T), below 2 MB) a large buffer instead starts
// HeadBytes before the boundary: its first HeadBytes are ordinary pages and the rest huge
// pages, so that a buffer reserved large but mostly filled little (the parser's object list)
// touches no huge page until it holds more than the head.
template <class T, std::size_t HeadBytes = 0>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t threshold = std::size_t(1) << 20;

  template <class U>
  struct rebind {
    using other = HugePageAllocator<U, HeadBytes>;
  };

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U, HeadBytes>&) {}  // NOLINT: rebinding

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < threshold) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + huge_page_size - 1) / huge_page_size * huge_page_size;
    // With a head: one huge page more, of which only the head's last bytes are used.
    constexpr std::size_t slack = HeadBytes > 0 ? huge_page_size : 0;
    auto* p = static_cast<unsigned char*>(std::aligned_alloc(huge_page_size, rounded + slack));
    if (!p) throw std::bad_alloc();
    advise_huge_pages(p + slack, rounded);
    return reinterpret_cast<T*>(p + slack - HeadBytes);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < threshold) {
      ::operator delete(p);
    } else {
      constexpr std::size_t slack = HeadBytes > 0 ? huge_page_size : 0;
      std::free(reinterpret_cast<unsigned char*>(p) + HeadBytes - slack);
    }
  }
  template <class U>
  bool operator==(const HugePageAllocator<U, HeadBytes>&) const { return true; }
};

}  // namespace solidray
