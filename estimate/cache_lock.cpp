#include "estimate/cache_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "reference/error.h"

namespace erp::estimate {

CacheLock::CacheLock(const std::string& folder, double timeout_s,
                     const std::function<void()>& waiting) {
  const std::string path = folder + "/lock";
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("cannot open the cache lock '" + path + "'");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool told = false;
  for (;;) {
    struct flock whole {};
    whole.l_type = F_WRLCK;
    whole.l_whence = SEEK_SET;
    if (fcntl(fd_, F_SETLK, &whole) == 0) return;
    if (errno != EACCES && errno != EAGAIN && errno != EINTR) {
      close(fd_);
      throw InputError("cannot lock the cache entry '" + path + "'");
    }
    if (!told && waiting) waiting();
    told = true;
    if (std::chrono::steady_clock::now() >= deadline) {
      close(fd_);
      throw InputError("gave up after " + std::to_string(static_cast<long long>(timeout_s)) +
                       " s waiting for another process's synthesis in '" + folder + "'");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

CacheLock::~CacheLock() {
  if (fd_ >= 0) close(fd_);  // closing the descriptor releases the lock
}

}  // namespace erp::estimate
