#pragma once
// A sweep of erp estimate run as separate processes: local ones (--jobs N) or the array tasks of
// a Slurm job (--slurm). Its folder holds everything needed to follow, gather or resume it:
//   sweep.json        the points, the command each runs, the outputs and the scheduler
//   job.sh            one point a run: `bash job.sh I`, or as array task I of sbatch --array
//   points/NNNN.json  point NNNN's report (the same `erp estimate --point NNNN` writes)
//   points/NNNN.log   its stderr; points/NNNN.status its exit status, written when it ends
// The gathered report, CSV and page are a local sweep's, with failed points marked.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/estimate_output.h"
#include "app/slurm.h"

namespace erp::app {

struct SweepPoint {
  std::string label;      // "pes=2, alpha_bits=8"
  nlohmann::json design;  // the report's "design", for a point that leaves no report
};

struct SweepRun {
  std::string folder;
  bool slurm = false;
  int jobs = 0;      // local processes at a time (not with slurm)
  bool wait = true;  // false: return once submitted (slurm)
  SlurmOptions slurm_options;
  double poll_s = 10;  // between looks at the queue and the points' files
  double wait_timeout_s = 48 * 3600.0;
};

// Creates the folder, runs or submits every point (each runs `executable` with `task_args`,
// `--point I` and `--out`), waits and gathers into `outputs`. Throws InputError for a folder that
// already holds a sweep or a scheduler that refuses the job (the folder is then removed), and
// PartialFailure when points failed (after gathering the rest).
void run_sweep(const std::vector<SweepPoint>& points, const std::string& executable,
               const std::vector<std::string>& task_args, const EstimateOutputs& outputs,
               const SweepRun& run);

// Gathers the sweep in `folder` into the outputs it names; InputError while points are still
// queued or running.
void gather_sweep(const std::string& folder);

// Runs again the points of the sweep in `folder` that have no result, the way they were run
// first (`run`'s jobs, wait and timeouts apply), then gathers.
void resume_sweep(const std::string& folder, const SweepRun& run);

// The command-line arguments of one point's run: `arguments` (an erp estimate command line,
// after "estimate") without the options that set up a distributed sweep or name its outputs.
std::vector<std::string> point_arguments(const std::vector<std::string>& arguments);

}  // namespace erp::app
