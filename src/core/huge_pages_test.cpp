#include "core/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace solidray {
namespace {

TEST(HugePageAllocator, LargeBuffersStartOnA2MBBoundaryAndSmallOnesWork) {
  std::vector<double, HugePageAllocator<double>> big(300000, 1.5);  // 2.4 MB
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % huge_page_size, 0u);
  for (double v : big) ASSERT_EQ(v, 1.5);
  big.resize(600000, 2.5);  // grows through the allocator again, keeping the contents
  EXPECT_EQ(big[299999], 1.5);
  EXPECT_EQ(big[599999], 2.5);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % huge_page_size, 0u);
  std::vector<int, HugePageAllocator<int>> small{1, 2, 3};
  small.push_back(4);
  EXPECT_EQ(small.size(), 4u);
  EXPECT_EQ(small[3], 4);
}

}  // namespace
}  // namespace solidray
