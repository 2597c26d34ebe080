// The thread pool's ways of splitting a loop: every index exactly once, under a balance one
// contiguous part per thread, in thread order, whose split follows the work, and along a
// balance the same parts without moving them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "reference/thread_pool.h"

namespace erp {
namespace {

struct Part {
  long long begin = -1, end = -1;
};

TEST(ThreadPool, ChunksCoverEveryIndexOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (long long n : {1LL, 2LL, 7LL, 1000LL}) {
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      pool.parallel_for(n, [&](long long b, long long e, int worker) {
        ASSERT_GE(worker, 0);
        ASSERT_LT(worker, pool.size());
        for (long long i = b; i < e; ++i) ++hits[i];
      });
      for (long long i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "n " << n << " i " << i;
    }
  }
}

TEST(ThreadPool, BalancedPartsAreContiguousInThreadOrderAndCoverEveryIndexOnce) {
  ThreadPool pool(3);
  ThreadPool::Balance balance(pool.size());
  for (int call = 0; call < 20; ++call) {
    const long long n = 50 + 37 * call;
    std::vector<Part> parts(static_cast<std::size_t>(pool.size()));
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
    pool.parallel_for(n, balance, [&](long long b, long long e, int worker) {
      ASSERT_EQ(parts[worker].begin, -1) << "one call per thread";
      parts[worker] = {b, e};
      for (long long i = b; i < e; ++i) ++hits[i];
    });
    for (long long i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "call " << call;
    long long at = 0;
    for (const Part& p : parts) {
      if (p.begin < 0) continue;  // an empty part is not called
      EXPECT_EQ(p.begin, at);
      at = p.end;
    }
    EXPECT_EQ(at, n);
  }
}

TEST(ThreadPool, BalanceGivesLessToTheSlowerPart) {
  // Indices below half cost far more than the rest: after a few calls thread 0, which holds
  // the start, must hold fewer indices than thread 1. Only the direction is asserted.
  ThreadPool pool(2);
  ThreadPool::Balance balance(pool.size());
  const long long n = 200;
  Part first;
  for (int call = 0; call < 8; ++call) {
    pool.parallel_for(n, balance, [&](long long b, long long e, int worker) {
      if (worker == 0) first = {b, e};
      for (long long i = b; i < e; ++i) {
        if (i < n / 2) std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
  }
  EXPECT_EQ(first.begin, 0);
  EXPECT_LT(first.end, n / 2);
}

TEST(ThreadPool, AlongSplitsWhereTheBalanceDoesAndLeavesItAsItIs) {
  // Skew the balance (thread 0's indices cost more), then a loop along it must get the parts
  // the next balanced loop gets, and must not move them: it is timed by nobody.
  ThreadPool pool(2);
  ThreadPool::Balance balance(pool.size());
  const long long n = 200;
  auto skewed = [&](long long b, long long e, int) {
    for (long long i = b; i < e; ++i) {
      if (i < n / 2) std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  };
  for (int call = 0; call < 4; ++call) pool.parallel_for(n, balance, skewed);
  std::vector<Part> along(2), next(2);
  for (int call = 0; call < 3; ++call) {
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
    pool.parallel_for_along(n, balance, [&](long long b, long long e, int worker) {
      along[worker] = {b, e};
      // Uneven on purpose: were this timed, the split would move.
      if (worker == 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      for (long long i = b; i < e; ++i) ++hits[i];
    });
    for (long long i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "call " << call;
  }
  pool.parallel_for(n, balance, [&](long long b, long long e, int worker) {
    next[worker] = {b, e};
  });
  EXPECT_LT(along[0].end, n / 2) << "the skewed split";
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(along[t].begin, next[t].begin) << "thread " << t;
    EXPECT_EQ(along[t].end, next[t].end) << "thread " << t;
  }
}

TEST(ThreadPool, GivenPartsGoToTheirThreadsAndEmptyOnesAreNotCalled) {
  ThreadPool pool(3);
  const std::vector<long long> bounds{0, 40, 40, 100};  // thread 1's part is empty
  std::vector<Part> parts(3);
  std::vector<std::atomic<int>> hits(100);
  pool.parallel_for_parts(bounds, [&](long long b, long long e, int worker) {
    parts[worker] = {b, e};
    for (long long i = b; i < e; ++i) ++hits[i];
  });
  for (int i = 0; i < 100; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
  EXPECT_EQ(parts[0].begin, 0);
  EXPECT_EQ(parts[0].end, 40);
  EXPECT_EQ(parts[1].begin, -1) << "an empty part is not called";
  EXPECT_EQ(parts[2].begin, 40);
  EXPECT_EQ(parts[2].end, 100);
  // One thread runs the whole range in one call, whatever the bounds of other threads.
  ThreadPool one(1);
  std::vector<Part> whole;
  one.parallel_for_parts({0, 100}, [&](long long b, long long e, int) { whole.push_back({b, e}); });
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].begin, 0);
  EXPECT_EQ(whole[0].end, 100);
}

}  // namespace
}  // namespace erp
