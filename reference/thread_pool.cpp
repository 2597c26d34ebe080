#include "reference/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace erp {
namespace {

// How long a thread spins for the next call before it sleeps.
constexpr auto kSpin = std::chrono::microseconds(200);

template <typename Ready>
bool spin_until(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > until) return false;
      // A pause, not a yield: with a thread per core there is nothing to yield to, and a yield
      // is a system call, which on a virtual machine costs more than the wait it fills.
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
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

ThreadPool::Balance::Balance(int threads)
    : share_(static_cast<std::size_t>(std::max(1, threads)), 1.0 / std::max(1, threads)),
      seconds_(share_.size(), 0.0) {}

void ThreadPool::run_chunks(const std::function<void(long long, long long, int)>& body, int id) {
  if (by_parts_) {
    const auto start = std::chrono::steady_clock::now();
    if (bounds_[id] < bounds_[id + 1]) body(bounds_[id], bounds_[id + 1], id);
    if (learning_ != nullptr) {
      learning_->seconds_[id] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return;
  }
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
  n_ = n;
  // Eight chunks a thread: small enough to even out, large enough to stay cheap.
  chunk_ = std::max(1LL, n / (8LL * size()));
  dispatch(body);
}

bool ThreadPool::splits(long long n, const Balance& balance) const {
  return !workers_.empty() && n > 1 && static_cast<int>(balance.share_.size()) == size();
}

std::vector<long long> ThreadPool::parts(long long n, const Balance& balance) const {
  const int threads = size();
  std::vector<long long> bounds(static_cast<std::size_t>(threads) + 1, n);
  bounds[0] = 0;
  if (!splits(n, balance)) return bounds;
  double cumulative = 0;
  for (int t = 1; t < threads; ++t) {
    cumulative += balance.share_[t - 1];
    bounds[t] = std::clamp(static_cast<long long>(std::llround(cumulative * n)), bounds[t - 1], n);
  }
  return bounds;
}

void ThreadPool::parallel_for_parts(const std::vector<long long>& bounds,
                                    const std::function<void(long long, long long, int)>& body) {
  if (workers_.empty() || bounds.size() != workers_.size() + 2) {
    if (bounds.size() >= 2 && bounds.front() < bounds.back())
      body(bounds.front(), bounds.back(), 0);
    return;
  }
  bounds_ = bounds;
  by_parts_ = true;
  dispatch(body);
  by_parts_ = false;
}

void ThreadPool::parallel_for_along(long long n, const Balance& balance,
                                    const std::function<void(long long, long long, int)>& body) {
  if (n <= 0) return;
  if (!splits(n, balance)) {
    body(0, n, 0);
    return;
  }
  parallel_for_parts(parts(n, balance), body);
}

void ThreadPool::parallel_for(long long n, Balance& balance,
                              const std::function<void(long long, long long, int)>& body) {
  if (n <= 0) return;
  if (!splits(n, balance)) {
    body(0, n, 0);
    return;
  }
  learning_ = &balance;
  parallel_for_parts(parts(n, balance), body);
  learning_ = nullptr;
  rebalance(balance);
}

void ThreadPool::rebalance(Balance& balance) const {
  const int threads = size();
  // Each part's speed (its share over its time) sets its next share; halfway there, so that
  // one noisy call does not swing the split.
  double total_rate = 0;
  std::vector<double> rate(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    rate[t] = balance.share_[t] / std::max(balance.seconds_[t], 1e-7);
    total_rate += rate[t];
  }
  for (int t = 0; t < threads; ++t) {
    const double target = std::clamp(rate[t] / total_rate, 0.02, 1.0);
    balance.share_[t] = 0.5 * (balance.share_[t] + target);
  }
  double sum = 0;
  for (double s : balance.share_) sum += s;
  for (double& s : balance.share_) s /= sum;
}

void ThreadPool::dispatch(const std::function<void(long long, long long, int)>& body) {
  body_ = &body;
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
