// Process memory (core/base/memory.h): resident memory follows memory the process touches,
// the heap in use follows allocations and frees.
#include "core/base/memory.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

namespace specula {
namespace {

TEST(Memory, ResidentBytesFollowTouchedMemory) {
  const auto before = residentBytes();
  ASSERT_TRUE(before.has_value());
  EXPECT_GT(*before, 1 << 20);  // a C++ test binary is bigger than 1 MiB
  // 64 MiB written page by page must become resident (large blocks come straight from mmap,
  // so they are fresh pages whatever the allocator kept before).
  constexpr std::size_t kBytes = std::size_t{64} << 20;
  auto block = std::make_unique<unsigned char[]>(kBytes);
  std::memset(block.get(), 0x5a, kBytes);
  const auto after = residentBytes();
  ASSERT_TRUE(after.has_value());
  EXPECT_GT(*after - *before, static_cast<std::int64_t>(kBytes / 2)) << *before << " -> " << *after;
  EXPECT_EQ(block[kBytes - 1], 0x5a);
  const auto peak = peakResidentBytes();
  ASSERT_TRUE(peak.has_value());
  EXPECT_GE(*peak, *after - (std::int64_t{1} << 20));  // VmHWM is sampled by the kernel in pages
}

TEST(Memory, HeapInUseFollowsSmallAllocationsAndFrees) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer replaces malloc: glibc's mallinfo2 then sees none of the allocations.
  GTEST_SKIP() << "glibc heap statistics are not kept under AddressSanitizer";
#endif
  const auto before = heapInUseBytes();
  ASSERT_TRUE(before.has_value());
  EXPECT_GT(*before, 0);
  // 8 MiB in 1 KiB blocks: below the mmap threshold, so from the heap proper.
  std::vector<std::unique_ptr<char[]>> blocks;
  for (int i = 0; i < 8 * 1024; ++i) blocks.push_back(std::make_unique<char[]>(1024));
  const auto during = heapInUseBytes();
  ASSERT_TRUE(during.has_value());
  EXPECT_GT(*during - *before, std::int64_t{8} << 20);
  blocks.clear();
  blocks.shrink_to_fit();
  const auto after = heapInUseBytes();
  ASSERT_TRUE(after.has_value());
  EXPECT_LT(*after - *before, std::int64_t{1} << 20);
}

}  // namespace
}  // namespace specula
