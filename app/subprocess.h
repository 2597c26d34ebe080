#pragma once
// Child processes for the distributed sweep: a command run to completion under a deadline with
// its output captured (sbatch, squeue), and a command started in the background with its output
// in a log file (a local --jobs point).

#include <sys/types.h>

#include <string>
#include <vector>

namespace erp::app {

struct CommandResult {
  bool started = false;    // false: not found or not executable
  bool timed_out = false;  // killed at the deadline
  int status = -1;         // exit status; 128 + N for signal N
  std::string output;      // stdout and stderr, interleaved
};

// Runs argv (argv[0] looked up on the PATH) and waits at most timeout_s seconds.
CommandResult run_command(const std::vector<std::string>& argv, double timeout_s);

// Starts argv in the background, stdout and stderr appended to `log`; -1 if fork fails.
pid_t start_logged(const std::vector<std::string>& argv, const std::string& log);

// The exit status of a finished child (128 + N for signal N), or -1 while it runs.
int poll_child(pid_t pid);

}  // namespace erp::app
