#include "core/small_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <utility>
#include <vector>

namespace solidray {
namespace {

TEST(SmallSort, SortsAsStdSortDoes) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(-5, 5), size(0, 16);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> v(static_cast<std::size_t>(size(rng)));
    for (double& x : v) x = value(rng) * 0.5;
    std::vector<double> expected = v;
    std::sort(expected.begin(), expected.end());
    sort_small(v.begin(), v.end());
    EXPECT_EQ(v, expected);
  }
}

TEST(SmallSort, IsStableUnderAPartialKey) {
  // Pairs compared by their first element only: equal keys keep their input order (the second
  // element counts up), as std::stable_sort keeps them.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> key(0, 3);
  for (int trial = 0; trial < 500; ++trial) {
    std::array<std::pair<int, int>, 12> v{};
    for (int i = 0; i < 12; ++i) v[static_cast<std::size_t>(i)] = {key(rng), i};
    auto expected = v;
    const auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::stable_sort(expected.begin(), expected.end(), by_key);
    sort_small(v.begin(), v.end(), by_key);
    EXPECT_EQ(v, expected);
  }
}

TEST(SmallSort, EmptyAndSingleRangesAreLeftAlone) {
  std::vector<int> none;
  sort_small(none.begin(), none.end());
  EXPECT_TRUE(none.empty());
  int one[1] = {3};
  sort_small(one, one + 1);
  EXPECT_EQ(one[0], 3);
}

}  // namespace
}  // namespace solidray
