#pragma once
// An exclusive lock on one synthesis cache entry, shared by every process that uses the cache:
// parallel sweep points (erp estimate --jobs, or Slurm array tasks on a shared file system) that
// need the same unit synthesise it once; the others wait here and then read the first one's
// result. fcntl record locks: released by the kernel when the holder exits, however it exits,
// and honoured over NFS.

#include <functional>
#include <string>

namespace erp::estimate {

class CacheLock {
 public:
  // Blocks until the lock on `folder`/lock is held; `waiting` is told once if another process
  // holds it. Throws InputError if the lock file cannot be opened, or after `timeout_s`.
  CacheLock(const std::string& folder, double timeout_s,
            const std::function<void()>& waiting = nullptr);
  ~CacheLock();
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace erp::estimate
