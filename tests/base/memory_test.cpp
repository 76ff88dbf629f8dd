// Resident memory (core/base/memory.h): known, and it follows memory the process touches.
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include "core/base/memory.h"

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

}  // namespace
}  // namespace specula
