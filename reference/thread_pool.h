#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace erp {

// A fixed set of worker threads for data-parallel loops. parallel_for hands out [0, n) in small
// contiguous chunks to whichever thread is free (rows of a slice cost unevenly: the floor of a
// scene is at its bottom); callers only ever write disjoint outputs per index, so results do
// not depend on the thread count. A renderer calls it a few times per slice, so between calls
// the threads spin a little before they sleep: waking a sleeping thread costs tens of
// microseconds on a virtual machine.
class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 0: all hardware threads
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls body(begin, end, worker) over chunks covering [0, n); worker is in [0, size()).
  void parallel_for(long long n, const std::function<void(long long, long long, int)>& body);

  // For a loop run again and again over data that stays (a renderer's ray buffer, slice after
  // slice): one contiguous part per thread, thread t always the t-th, so each keeps its part
  // of the data in its own cache; handing chunks to whichever thread is free moves the data
  // between cores at every call, which costs more than the loop. The split points move after
  // every call so that the parts take equal time.
  class Balance {
   public:
    explicit Balance(int threads = 1);

   private:
    friend class ThreadPool;
    std::vector<double> share_;    // fraction of [0, n) per thread, summing to 1
    std::vector<double> seconds_;  // each part's time in the last call
  };
  void parallel_for(long long n, Balance& balance,
                    const std::function<void(long long, long long, int)>& body);
  // Split where `balance` would split now, and left as it is: for a pass over the same data
  // between two balanced loops (a ray buffer's rows), so each thread works on the rows it holds.
  void parallel_for_along(long long n, const Balance& balance,
                          const std::function<void(long long, long long, int)>& body);
  // Where `balance` would split [0, n) now: size() + 1 bounds, part t = [bounds[t], bounds[t+1]).
  std::vector<long long> parts(long long n, const Balance& balance) const;
  // Thread t runs part t of the given bounds (size() + 1 of them, ascending), if not empty: for
  // a loop over other indices that follow a balanced loop's parts (the voxel rows under its ray
  // rows).
  void parallel_for_parts(const std::vector<long long>& bounds,
                          const std::function<void(long long, long long, int)>& body);

 private:
  void worker_loop(int id);
  // Runs chunks until none is left, or thread id's part under a balance.
  void run_chunks(const std::function<void(long long, long long, int)>& body, int id);
  void dispatch(const std::function<void(long long, long long, int)>& body);
  // Whether the balance splits a loop of n over the threads (else one call runs it all).
  bool splits(long long n, const Balance& balance) const;
  // New shares from the parts' times in the last call.
  void rebalance(Balance& balance) const;

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(long long, long long, int)>* body_ = nullptr;
  long long n_ = 0, chunk_ = 1;
  bool by_parts_ = false;          // each thread runs its part of bounds_
  Balance* learning_ = nullptr;    // and records the part's time in it
  std::vector<long long> bounds_;  // part t is [bounds_[t], bounds_[t + 1]) while by_parts_
  std::atomic<long long> next_{0};
  std::atomic<long long> generation_{0};
  std::atomic<int> pending_{0}, sleeping_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace erp
