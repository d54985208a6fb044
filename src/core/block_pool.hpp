#pragma once

// Blocks of one size for objects that are made by the thousand and kept until the end (the
// parser's textures, ~1.9 KB each), in memory that faults in cheaply. Every fresh 4 KB page
// costs a fault of ~9 µs on the machines measured, a page inside a transparent huge page
// (core/huge_pages.hpp) far less; but the first touch of a huge page fills all 2 MB of it, so
// a small scene should not touch one. A pool therefore hands out its blocks in order from a
// region laid out as
//
//     [ head: 256 KB of ordinary pages | 8 MB advised for huge pages ]
//                                       ^ a 2 MB boundary
//
// and takes a fresh region when one is used up. Freed blocks are kept on a free list and
// handed out again first; the regions are returned when the pool is destroyed (the pools of
// pooled_allocator.hpp never are). Thread-safe: blocks may be freed on any thread.

#include <cstddef>
#include <cstdlib>
#include <mutex>
#include <new>
#include <vector>

#include "core/huge_pages.hpp"

namespace solidray {

class BlockPool {
 public:
  static constexpr std::size_t head_bytes = std::size_t(256) << 10;
  static constexpr std::size_t huge_bytes = std::size_t(8) << 20;

  // `block_size` a multiple of `block_align` (as sizeof is of alignof), which is at most
  // the alignment operator new gives (a region starts 2 MB − 256 KB past such an address).
  BlockPool(std::size_t block_size, std::size_t block_align)
      : block_(round_up(block_size < sizeof(void*) ? sizeof(void*) : block_size,
                        block_align < alignof(void*) ? alignof(void*) : block_align)) {}
  ~BlockPool() {
    for (void* r : regions_) std::free(r);
  }
  BlockPool(const BlockPool&) = delete;
  BlockPool& operator=(const BlockPool&) = delete;

  void* allocate() {
    const std::lock_guard lock(mutex_);
    if (free_) {
      void* p = free_;
      free_ = *static_cast<void**>(p);
      return p;
    }
    if (static_cast<std::size_t>(end_ - next_) < block_) add_region();
    void* p = next_;
    next_ += block_;
    return p;
  }

  void deallocate(void* p) {
    const std::lock_guard lock(mutex_);
    *static_cast<void**>(p) = free_;
    free_ = p;
  }

  std::size_t block_size() const { return block_; }

 private:
  static std::size_t round_up(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

  void add_region() {
    // One allocation a huge page larger than needed, so that a 2 MB boundary lies one head
    // past its start; only address space until written.
    auto* base = static_cast<std::byte*>(std::aligned_alloc(huge_page_size, huge_page_size + huge_bytes));
    if (!base) throw std::bad_alloc();
    regions_.push_back(base);
    std::byte* const boundary = base + huge_page_size;
    advise_huge_pages(boundary, huge_bytes);
    next_ = boundary - head_bytes;
    end_ = boundary + huge_bytes;
  }

  std::mutex mutex_;
  const std::size_t block_;
  std::byte* next_ = nullptr;  // the unused part of the current region
  std::byte* end_ = nullptr;
  void* free_ = nullptr;  // freed blocks, linked through their first bytes
  std::vector<void*> regions_;
};

}  // namespace solidray
