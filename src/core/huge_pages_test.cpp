#include "core/huge_pages.hpp"


#include <gtest/gtest.h>

#include <set>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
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

// With a head, a large buffer starts that many bytes before a 2 MB boundary (ordinary pages
// first, huge pages after), and still holds and grows its contents.
#if defined(SOLIDRAY_HUGE_PAGE_HEAP)
// The VmFlags line of the mapping of /proc/self/smaps that holds `p` ("" if none).
std::string vm_flags_of(const void* p) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-') inside = lo <= a && a < hi;
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

bool transparent_huge_pages_available() {
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text;
  std::getline(mode, text);
  return !text.empty() && text.find("[never]") == std::string::npos;
}

// After the call, a 4 MB block — which glibc would otherwise map on its own, in 4 KB pages
// — comes from the heap range advised as huge pages ("hg" in its mapping's flags). Its last
// byte is tested: the heap's first partial 2 MB, where the block may begin, cannot be huge.
TEST(HugePageHeap, LargeBlocksComeFromTheAdvisedHeap) {
  if (!transparent_huge_pages_available()) GTEST_SKIP() << "no transparent huge pages here";
  place_heap_in_huge_pages(std::size_t(16) << 20);
  void* volatile large = std::malloc(std::size_t(4) << 20);
  const char* last = static_cast<const char*>(large) + (std::size_t(4) << 20) - 1;
  EXPECT_NE(vm_flags_of(last).find(" hg"), std::string::npos) << vm_flags_of(last);
  std::free(large);
}
#endif

}  // namespace
}  // namespace solidray
