#pragma once
// Shared by the kernel C-simulation testbenches and the Verilator benches: the seed (fixed by
// default so every run is the same; ERP_SEED=<n> replays one, ERP_SEED=random draws a fresh one;
// always printed), a seeded generator, mismatch counting that prints the first differing beat,
// and the verdict.

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace erp::tb {

constexpr std::uint64_t kDefaultSeed = 1;

// The bench's seed from ERP_SEED (a number, or "random"), else kDefaultSeed; printed with the
// line that replays it.
inline std::uint64_t bench_seed(const char* name) {
  const char* env = std::getenv("ERP_SEED");
  std::uint64_t seed = kDefaultSeed;
  if (env && std::string(env) == "random") {
    std::random_device device;
    seed = (std::uint64_t{device()} << 32) | device();
  } else if (env && *env) {
    seed = std::strtoull(env, nullptr, 10);
  }
  std::printf("%s: seed %" PRIu64 " (replay with ERP_SEED=%" PRIu64 ")\n", name, seed, seed);
  return seed;
}

class Bench {
 public:
  explicit Bench(const char* name) : name_(name), seed_(bench_seed(name)) { rng_.seed(seed_); }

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
