// The large-buffer allocator's kept blocks: a freed huge-page block comes back to the next
// allocation of its size, what must start empty still does (a kept block is not cleared), and
// no more than kKeptBlocks are held. Each test uses sizes of its own, since a test binary run
// whole shares one cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "reference/large_pages.h"
#include "reference/ray_buffer.h"
#include "reference/thread_pool.h"

namespace erp {
namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

TEST(LargePages, AFreedBlockIsReusedAndAValueInitialisedVectorStillStartsAtZero) {
  constexpr std::size_t kCount = (std::size_t{3} << 20) / sizeof(int);  // 3 MiB: a 4 MiB block
  std::uintptr_t first = 0;
  {
    LargeVector<int> dirty(kCount);
    first = address(dirty.data());
    std::fill(dirty.begin(), dirty.end(), 7);
  }
  {
    LargeVector<int> again(kCount);
    EXPECT_EQ(address(again.data()), first) << "the kept block was not reused";
    EXPECT_TRUE(std::all_of(again.begin(), again.end(), [](int v) { return v == 0; }));
  }
  // The block is kept again; a smaller allocation does not get it.
  const LargeVector<int> smaller(kCount / 2);
  EXPECT_NE(address(smaller.data()), first);
}

TEST(LargePages, ANewRayBufferIsEmptyInAReusedBlock) {
  // 400 x 400 rays of 16 bytes: 2.4 MiB, one 4 MiB block, filled and freed before each buffer.
  const Lattice lattice{0.0, 0, 399};
  ThreadPool pool(3);
  for (ThreadPool* p : {static_cast<ThreadPool*>(nullptr), &pool}) {
    std::uintptr_t first = 0;
    {
      RayBuffer dirty(lattice, lattice);
      first = address(dirty.rays.data());
      std::fill(dirty.rays.begin(), dirty.rays.end(), Rgba{1, 2, 3, 4});
    }
    const RayBuffer fresh(lattice, lattice, p);
    ASSERT_EQ(address(fresh.rays.data()), first) << "the kept block was not reused";
    for (const Rgba& r : fresh.rays) {
      ASSERT_TRUE(r.r == 0 && r.g == 0 && r.b == 0 && r.a == 0) << (p ? "over the pool" : "");
    }
  }
}

TEST(LargePages, NoMoreThanTheKeptBlocksAreHeld) {
  constexpr std::size_t kBytes = std::size_t{9} << 20;  // a 10 MiB block
  const std::size_t blocks = HugeBlockCache::kKeptBlocks + 3;
  ASSERT_LE(HugeBlockCache::kept_blocks(), HugeBlockCache::kKeptBlocks);
  {
    std::vector<LargeVector<char>> held;
    for (std::size_t i = 0; i < blocks; ++i) held.emplace_back(kBytes);
  }
  EXPECT_EQ(HugeBlockCache::kept_blocks(), HugeBlockCache::kKeptBlocks);
  std::vector<LargeVector<char>> again;
  for (std::size_t i = 0; i < blocks; ++i) again.emplace_back(kBytes);
  EXPECT_LT(HugeBlockCache::kept_blocks(), HugeBlockCache::kKeptBlocks) << "none was taken";
}

}  // namespace
}  // namespace erp
