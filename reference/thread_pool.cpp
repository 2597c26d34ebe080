#include "reference/thread_pool.h"

#include <algorithm>

namespace erp {

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

namespace {
void run_chunk(const std::function<void(long long, long long, int)>& body, long long n, int parts,
               int id) {
  const long long begin = n * id / parts, end = n * (id + 1) / parts;
  if (begin < end) body(begin, end, id);
}
}  // namespace

void ThreadPool::parallel_for(long long n,
                              const std::function<void(long long, long long, int)>& body) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    body(0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  run_chunk(body, n, size(), 0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  body_ = nullptr;
}

void ThreadPool::worker_loop(int id) {
  long long seen = 0;
  while (true) {
    const std::function<void(long long, long long, int)>* body;
    long long n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      body = body_;
      n = n_;
    }
    run_chunk(*body, n, size(), id);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

}  // namespace erp
