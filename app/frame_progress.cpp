#include "app/frame_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "reference/frame.h"

namespace erp::app {

FrameProgress::FrameProgress(std::string command)
    : command_(std::move(command)),
      start_(std::chrono::steady_clock::now()),
      tty_(isatty(STDERR_FILENO) != 0) {}

FrameProgress::~FrameProgress() {
  if (tty_ && last_decile_ >= 0) std::fprintf(stderr, "\n");
}

void FrameProgress::update(long long done, long long total, const std::string& what) {
  const double elapsed = seconds_since(start_);
  if (elapsed < 3 || total <= 0) return;  // short runs stay quiet
  const int percent = static_cast<int>(std::min<long long>(100, 100 * done / total));
  if (tty_) {
    std::fprintf(stderr, "\rerp %s: [%-25.*s] %3d%% %s, %.0f s", command_.c_str(), percent / 4,
                 "#########################", percent, what.c_str(), elapsed);
  } else if (percent / 10 != last_decile_) {
    std::fprintf(stderr, "erp %s: %d%% (%s, %.0f s)\n", command_.c_str(), percent, what.c_str(),
                 elapsed);
  }
  last_decile_ = percent / 10;
}

}  // namespace erp::app
