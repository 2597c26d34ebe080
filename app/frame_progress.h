#pragma once
// A progress line on stderr for simulations that run longer than a few seconds: a bar on a
// terminal, a line per tenth otherwise.

#include <chrono>
#include <string>

namespace erp::app {

class FrameProgress {
 public:
  explicit FrameProgress(std::string command);
  ~FrameProgress();
  // `done` of `total` steps (slices of all frames).
  void update(long long done, long long total, const std::string& what);

 private:
  std::string command_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  int last_decile_ = -1;
};

}  // namespace erp::app
