#include "app/slurm.h"

#include <sstream>

#include "app/subprocess.h"
#include "estimate/synthesis.h"
#include "reference/error.h"

namespace erp::app {
namespace {

constexpr double kCommandTimeoutS = 60;

std::string last_line(const std::string& text) {
  std::stringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.empty() ? "no output" : last;
}

}  // namespace

void require_slurm() {
  for (const char* tool : {"sbatch", "squeue"}) {
    if (!estimate::on_path(tool)) {
      throw InputError(std::string(tool) +
                       " is not on the PATH: --slurm needs Slurm's client commands (Debian's "
                       "slurm-client); --jobs N runs the points here instead");
    }
  }
}

std::string slurm_submit(const std::string& script, const std::string& tasks, const SlurmOptions& o,
                         const std::string& log_pattern, const std::string& folder) {
  require_slurm();
  std::vector<std::string> argv = {"sbatch",
                                   "--parsable",
                                   "--array=" + tasks,
                                   "--job-name=erp-estimate",
                                   "--output=" + log_pattern,
                                   "--chdir=" + folder};
  if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
  if (!o.time.empty()) argv.push_back("--time=" + o.time);
  if (!o.mem.empty()) argv.push_back("--mem=" + o.mem);
  if (o.cpus > 0) argv.push_back("--cpus-per-task=" + std::to_string(o.cpus));
  argv.insert(argv.end(), o.extra.begin(), o.extra.end());
  argv.push_back(script);
  const CommandResult r = run_command(argv, kCommandTimeoutS);
  if (r.timed_out) {
    throw InputError("sbatch did not return within 60 s: is the Slurm controller up?");
  }
  if (r.status != 0) {
    throw InputError("sbatch failed (exit " + std::to_string(r.status) +
                     "): " + last_line(r.output));
  }
  // --parsable: "ID" or "ID;cluster".
  const std::string first = last_line(r.output);
  const std::string id = first.substr(0, first.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("sbatch printed no job ID: " + first);
  }
  return id;
}

SlurmQueue slurm_queue(const std::vector<std::string>& job_ids) {
  SlurmQueue q;
  if (job_ids.empty()) {
    q.answered = true;
    return q;
  }
  std::string ids;
  for (const std::string& id : job_ids) ids += (ids.empty() ? "" : ",") + id;
  // -r: one line an array task; finished tasks are not listed.
  const CommandResult r = run_command(
      {"squeue", "--noheader", "--array", "--jobs=" + ids, "--format=%i %T"}, kCommandTimeoutS);
  if (!r.started) {
    q.error = "squeue is not on the PATH";
    return q;
  }
  if (r.timed_out) {
    q.error = "squeue did not return within 60 s";
    return q;
  }
  if (r.status != 0) {
    // A job that has left the controller's memory is no longer queued.
    if (r.output.find("Invalid job id") != std::string::npos) {
      q.answered = true;
      return q;
    }
    q.error = last_line(r.output);
    return q;
  }
  q.answered = true;
  std::stringstream in(r.output);
  std::string task, state;
  while (in >> task >> state) {
    if (state == "RUNNING" || state == "COMPLETING") {
      ++q.running;
    } else {
      ++q.pending;
    }
  }
  return q;
}

}  // namespace erp::app
