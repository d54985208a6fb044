#pragma once

#include <cstdint>

namespace solidray {

// splitmix64's finaliser: a well-mixed 64-bit hash. Everything the renderer decides "at
// random" (jitter, sample rotations, noise permutations, cell points) hashes what it is
// about — a pixel, a ray, a point — with it, so that images do not depend on the order of
// the work or the thread count.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace solidray
