#include "reference/thread_pool.h"

#include <algorithm>
#include <chrono>

namespace erp {
namespace {

// How long a thread spins for the next call before it sleeps.
constexpr auto kSpin = std::chrono::microseconds(200);

template <typename Ready>
bool spin_until(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::yield();
  }
  return true;
}

}  // namespace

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

void ThreadPool::run_chunks(const std::function<void(long long, long long, int)>& body, int id) {
  while (true) {
    const long long begin = next_.fetch_add(chunk_);
    if (begin >= n_) return;
    body(begin, std::min(n_, begin + chunk_), id);
  }
}

void ThreadPool::parallel_for(long long n,
                              const std::function<void(long long, long long, int)>& body) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    body(0, n, 0);
    return;
  }
  body_ = &body;
  n_ = n;
  // Eight chunks a thread: small enough to even out, large enough to stay cheap.
  chunk_ = std::max(1LL, n / (8LL * size()));
  next_.store(0);
  pending_.store(static_cast<int>(workers_.size()));
  generation_.fetch_add(1);
  if (sleeping_.load() > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }  // a thread between its check and its wait
    start_.notify_all();
  }
  run_chunks(body, 0);
  if (!spin_until([this] { return pending_.load() == 0; })) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_.load() == 0; });
  }
  body_ = nullptr;
}

void ThreadPool::worker_loop(int id) {
  long long seen = 0;
  while (true) {
    auto ready = [&] { return stop_.load() || generation_.load() != seen; };
    if (!spin_until(ready)) {
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleeping_;
      start_.wait(lock, ready);
      --sleeping_;
    }
    if (stop_.load()) return;
    seen = generation_.load();
    run_chunks(*body_, id);
    if (pending_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace erp
