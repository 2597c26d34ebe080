#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace erp {

// A fixed set of worker threads for data-parallel loops. parallel_for splits [0, n) into one
// contiguous chunk per thread; callers only ever write disjoint outputs per index, so results do
// not depend on the thread count.
class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 0: all hardware threads
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls body(begin, end, worker) over chunks covering [0, n); worker is in [0, size()).
  void parallel_for(long long n, const std::function<void(long long, long long, int)>& body);

 private:
  void worker_loop(int id);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(long long, long long, int)>* body_ = nullptr;
  long long n_ = 0;
  long long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace erp
