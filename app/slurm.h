#pragma once
// The Slurm client commands erp estimate --slurm drives: sbatch to submit a job array, squeue to
// follow it. Every call is bounded by a timeout; a missing command or a controller that does not
// answer is an InputError naming it (one line, exit status 2).

#include <string>
#include <vector>

namespace erp::app {

struct SlurmOptions {
  std::string partition, time, mem;  // sbatch's --partition, --time, --mem ("" for its default)
  int cpus = 0;                      // --cpus-per-task (0: its default)
  std::vector<std::string> extra;    // passed to sbatch as they are (--slurm-arg)
};

// Throws InputError unless sbatch and squeue are on the PATH.
void require_slurm();

// Submits `script` as an array job over `tasks` (e.g. "1-6" or "4,5"), each task's output in
// `log_pattern` (sbatch --output; %4a is the task's index, four digits) and run in `folder`.
// Returns the job's ID.
std::string slurm_submit(const std::string& script, const std::string& tasks,
                         const SlurmOptions& options, const std::string& log_pattern,
                         const std::string& folder);

struct SlurmQueue {
  bool answered = false;  // squeue reached the controller
  int running = 0, pending = 0;
  std::string error;  // when it did not: squeue's last line
};

// The array tasks of `job_ids` still queued or running.
SlurmQueue slurm_queue(const std::vector<std::string>& job_ids);

}  // namespace erp::app
