#pragma once
// Shared by the kernel C-simulation testbenches: a seeded generator (seed printed, or taken from
// ERP_SEED to replay), mismatch counting that prints the first differing beat, and the verdict.

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace erp::tb {

class Bench {
 public:
  explicit Bench(const char* name) : name_(name) {
    const char* env = std::getenv("ERP_SEED");
    seed_ = env ? std::strtoull(env, nullptr, 10) : std::random_device{}();
    rng_.seed(seed_);
    std::printf("%s: seed %" PRIu64 " (replay with ERP_SEED=%" PRIu64 ")\n", name_, seed_, seed_);
  }

  std::mt19937_64& rng() { return rng_; }
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng_);
  }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  // Counts one compared beat; prints the first mismatch in full.
  void check(bool equal, const std::string& what) {
    ++beats_;
    if (equal) return;
    if (mismatches_ == 0)
      std::printf("%s: first mismatch at beat %lld: %s\n", name_, beats_ - 1, what.c_str());
    ++mismatches_;
  }
  long long beats() const { return beats_; }

  int finish() const {
    std::printf("%s: %lld beats, %lld mismatches: %s\n", name_, beats_, mismatches_,
                mismatches_ == 0 && beats_ > 0 ? "PASS" : "FAIL");
    return mismatches_ == 0 && beats_ > 0 ? 0 : 1;
  }

 private:
  const char* name_;
  std::uint64_t seed_ = 0;
  std::mt19937_64 rng_;
  long long beats_ = 0, mismatches_ = 0;
};

}  // namespace erp::tb
