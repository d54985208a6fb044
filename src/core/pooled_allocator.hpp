#pragma once

// A stateless std::allocator replacement that takes single objects from a BlockPool (one per
// object type, made on first use and kept for the whole program) and arrays from operator
// new. For std::allocate_shared of a type made by the thousand: the block holds the shared
// pointer's count and the object together.

#include <cstddef>
#include <new>

#include "core/block_pool.hpp"

namespace solidray {

template <class T>
struct PooledAllocator {
  using value_type = T;

  PooledAllocator() = default;
  template <class U>
  PooledAllocator(const PooledAllocator<U>&) {}  // NOLINT: rebinding

  static BlockPool& pool() {
    // Never destroyed: blocks may still be freed while static objects are torn down.
    static BlockPool* const p = new BlockPool(sizeof(T), alignof(T));
    return *p;
  }

  T* allocate(std::size_t n) {
    if (n == 1) return static_cast<T*>(pool().allocate());
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n == 1)
      pool().deallocate(p);
    else
      ::operator delete(p);
  }
  template <class U>
  bool operator==(const PooledAllocator<U>&) const { return true; }
};

}  // namespace solidray
