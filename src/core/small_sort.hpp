#pragma once

#include <functional>
#include <iterator>
#include <utility>

namespace solidray {

// Insertion sort of [first, last), for the few roots, crossings or spans one ray query finds
// (a dozen at most): no calls and no set-up, where std::sort first takes its introsort path.
// Stable — equal elements keep their order — which is also what std::sort does on ranges of
// 16 or fewer (it then runs only its own insertion sort), so either gives the same result there.
// (On fixed arrays GCC 12 also warns about std::sort's long-range path it cannot rule out.)
template <class It, class Less = std::less<>>
constexpr void sort_small(It first, It last, Less less = {}) {
  if (first == last) return;
  for (It i = std::next(first); i != last; ++i) {
    auto value = std::move(*i);
    It j = i;
    for (; j != first && less(value, *std::prev(j)); --j) *j = std::move(*std::prev(j));
    *j = std::move(value);
  }
}

}  // namespace solidray
