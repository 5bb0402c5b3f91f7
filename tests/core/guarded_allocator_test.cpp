#include "shakebox/core/guarded_allocator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

namespace shakebox {
namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// What the guard is for: the elements of two threads' scratch never lie within a guard
// (4 KiB, more than a core's prefetchers run past the end of a stream) of each other's,
// however small the blocks and in whatever order they were allocated.
TEST(GuardedAllocator, BlocksKeepAGuardBetweenThem) {
  constexpr std::size_t guard = core::GuardedAllocator<double>::kGuard;
  std::vector<core::GuardedVector<std::uint8_t>> blocks;
  for (std::size_t n : {1u, 64u, 1138u, 5000u, 3u, 70000u}) blocks.emplace_back(n, std::uint8_t{1});
  for (std::size_t a = 0; a < blocks.size(); ++a) {
    EXPECT_EQ(address(blocks[a].data()) % 64, 0u);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (a == b) continue;
      const std::uintptr_t a0 = address(blocks[a].data()), a1 = a0 + blocks[a].size();
      const std::uintptr_t b0 = address(blocks[b].data()), b1 = b0 + blocks[b].size();
      EXPECT_TRUE(a1 + guard <= b0 || b1 + guard <= a0) << a << " " << b;
    }
  }
}

// Growing, copying and swapping keep the values and free what they allocated (a wrong
// block start in deallocate would corrupt the heap here).
TEST(GuardedAllocator, VectorsGrowCopyAndSwap) {
  core::GuardedVector<double> a;
  for (int i = 0; i < 10000; ++i) a.push_back(static_cast<double>(i));
  core::GuardedVector<double> b = a;
  b.resize(20000, 2.0);
  a.swap(b);
  EXPECT_EQ(a.size(), 20000u);
  EXPECT_EQ(b.size(), 10000u);
  EXPECT_DOUBLE_EQ(std::accumulate(b.begin(), b.end(), 0.0), 9999.0 * 10000.0 / 2.0);
  EXPECT_DOUBLE_EQ(a[19999], 2.0);
  EXPECT_DOUBLE_EQ(a[5000], 5000.0);
}

}  // namespace
}  // namespace shakebox
