#include "app/estimate_sweep.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "app/cli_main.h"
#include "app/subprocess.h"
#include "reference/error.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// A controller that stays silent this long ends the wait (the sweep can be gathered later).
constexpr double kControllerSilenceS = 120;
// How long a finished task's status file may take to appear on a shared file system.
constexpr double kStatusGraceS = 10;

struct Plan {
  std::string folder, cwd, executable;
  std::vector<std::string> arguments;
  std::vector<SweepPoint> points;
  EstimateOutputs outputs;
  bool slurm = false;
  int jobs = 1;
  SlurmOptions slurm_options;
  std::vector<std::string> job_ids;
};

std::string point_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d", index);
  return name;
}

std::string point_path(const std::string& folder, int index, const char* suffix) {
  return folder + "/points/" + point_name(index) + suffix;
}

std::string shell_quote(const std::string& text) {
  std::string q = "'";
  for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  write_text(partial, text);
  fs::rename(partial, path);
}

json plan_json(const Plan& p) {
  json points = json::array();
  for (const SweepPoint& s : p.points) points.push_back({{"label", s.label}, {"design", s.design}});
  return {{"erp_sweep", 1},
          {"cwd", p.cwd},
          {"executable", p.executable},
          {"arguments", p.arguments},
          {"points", points},
          {"outputs", {{"json", p.outputs.json}, {"csv", p.outputs.csv}, {"html", p.outputs.html}}},
          {"scheduler", p.slurm ? "slurm" : "local"},
          {"jobs", p.jobs},
          {"slurm",
           {{"partition", p.slurm_options.partition},
            {"time", p.slurm_options.time},
            {"mem", p.slurm_options.mem},
            {"cpus", p.slurm_options.cpus},
            {"extra", p.slurm_options.extra}}},
          {"job_ids", p.job_ids}};
}

void save_plan(const Plan& p) { write_atomically(p.folder + "/sweep.json", plan_json(p).dump(2)); }

Plan load_plan(const std::string& folder) {
  const std::string path = folder + "/sweep.json";
  if (!fs::exists(path)) throw InputError("'" + folder + "' holds no sweep (no sweep.json)");
  Plan p;
  try {
    const json j = json::parse(read_file(path));
    p.folder = fs::absolute(folder).lexically_normal().string();
    p.cwd = j.at("cwd");
    p.executable = j.at("executable");
    p.arguments = j.at("arguments").get<std::vector<std::string>>();
    for (const json& s : j.at("points")) p.points.push_back({s.at("label"), s.at("design")});
    p.outputs = {j.at("outputs").at("json"), j.at("outputs").at("csv"), j.at("outputs").at("html")};
    p.slurm = j.at("scheduler") == "slurm";
    p.jobs = j.at("jobs");
    const json& s = j.at("slurm");
    p.slurm_options = {s.at("partition"), s.at("time"), s.at("mem"), s.at("cpus"),
                       s.at("extra").get<std::vector<std::string>>()};
    p.job_ids = j.at("job_ids").get<std::vector<std::string>>();
  } catch (const json::exception& e) {
    throw InputError("'" + path + "' is not a sweep's description: " + e.what());
  }
  return p;
}

// One point a run, the same for a local process (`bash job.sh I`) and a Slurm array task.
void write_job_script(const Plan& p) {
  std::string command = shell_quote(p.executable) + " estimate";
  for (const std::string& a : p.arguments) command += " " + shell_quote(a);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# erp estimate: one design point of the sweep in " << p.folder << "\n"
    << "# Run as `bash job.sh I`, or as array task I of `sbatch --array`.\n"
    << "i=${1:-${SLURM_ARRAY_TASK_ID:?give the point index}}\n"
    << "n=$(printf %04d \"$i\")\n"
    << "points=" << shell_quote(p.folder + "/points") << "\n"
    << "cd " << shell_quote(p.cwd) << " || exit 1\n"
    << command << " --point \"$i\" --out \"$points/$n.json\"\n"
    << "status=$?\n"
    << "echo \"$status\" >\"$points/$n.status.partial\" && "
       "mv -f \"$points/$n.status.partial\" \"$points/$n.status\"\n"
    << "exit \"$status\"\n";
  write_text(p.folder + "/job.sh", s.str());
}

enum class State { kOk, kFailed, kMissing };

struct PointResult {
  State state = State::kMissing;
  json report;
  std::string reason;
  int exit_status = -1;
};

// The line of a point's log that says why it failed: erp's own error line, else the last one.
std::string why_from_log(const std::string& log) {
  std::stringstream in(read_file(log));
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last = line;
    if (line.rfind("erp: error:", 0) == 0 || line.rfind("erp: internal error:", 0) == 0) {
      error = line;
    }
  }
  return !error.empty() ? error : !last.empty() ? last : "its log is empty";
}

PointResult read_point(const Plan& p, int index) {
  PointResult r;
  const std::string status_path = point_path(p.folder, index, ".status");
  if (!fs::is_regular_file(status_path)) return r;
  try {
    r.exit_status = std::stoi(read_file(status_path));
  } catch (const std::exception&) {
    r.exit_status = -1;
  }
  const std::string log = point_path(p.folder, index, ".log");
  if (r.exit_status != 0) {
    r.state = State::kFailed;
    r.reason = "exit status " + std::to_string(r.exit_status) + ": " + why_from_log(log);
    return r;
  }
  try {
    r.report = json::parse(read_file(point_path(p.folder, index, ".json")));
    r.state = State::kOk;
  } catch (const json::exception&) {
    r.state = State::kFailed;
    r.reason = "exit status 0 but no readable report";
  }
  return r;
}

struct Tally {
  int ok = 0, failed = 0, missing = 0;
  bool operator!=(const Tally& o) const {
    return ok != o.ok || failed != o.failed || missing != o.missing;
  }
};

Tally tally(const Plan& p, const std::vector<int>& indices) {
  Tally t;
  for (const int i : indices) {
    const State s = read_point(p, i).state;
    (s == State::kOk ? t.ok : s == State::kFailed ? t.failed : t.missing) += 1;
  }
  return t;
}

std::string task_list(const std::vector<int>& indices) {
  std::string list;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t end = k;
    while (end + 1 < indices.size() && indices[end + 1] == indices[end] + 1) ++end;
    list += (list.empty() ? "" : ",") + std::to_string(indices[k]);
    if (end > k) list += "-" + std::to_string(indices[end]);
    k = end + 1;
  }
  return list;
}

// Clears what an earlier run of these points left (regular files only).
void clear_points(const Plan& p, const std::vector<int>& indices) {
  for (const int i : indices) {
    for (const char* suffix : {".json", ".status", ".log", ".status.partial"}) {
      const std::string path = point_path(p.folder, i, suffix);
      if (fs::is_regular_file(path)) fs::remove(path);
    }
  }
}

void progress_line(const Tally& t, int running, int pending, std::size_t total) {
  std::fprintf(stderr, "erp estimate: sweep: %d done, %d failed, %d running, %d pending of %zu\n",
               t.ok, t.failed, running, pending, total);
}

std::string gather_hint(const Plan& p) { return "erp estimate --gather " + p.folder + " later"; }

void run_local(const Plan& p, const std::vector<int>& indices, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::map<pid_t, int> running;
  std::size_t next = 0;
  Tally shown{-1, -1, -1};
  int shown_running = -1;
  while (next < indices.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < p.jobs && next < indices.size()) {
      const int i = indices[next++];
      const pid_t pid = start_logged({"bash", p.folder + "/job.sh", std::to_string(i)},
                                     point_path(p.folder, i, ".log"));
      if (pid < 0) throw InputError("cannot start a process for point " + std::to_string(i));
      running[pid] = i;
    }
    for (auto it = running.begin(); it != running.end();) {
      const int status = poll_child(it->first);
      if (status < 0) {
        ++it;
        continue;
      }
      // A script killed before it could say: its status is the signal's.
      const std::string status_path = point_path(p.folder, it->second, ".status");
      if (!fs::exists(status_path)) write_atomically(status_path, std::to_string(status) + "\n");
      it = running.erase(it);
    }
    const Tally t = tally(p, indices);
    const int now_running = static_cast<int>(running.size());
    if (t != shown || now_running != shown_running) {
      progress_line(t, now_running, static_cast<int>(indices.size() - next), indices.size());
      shown = t;
      shown_running = now_running;
    }
    if (Clock::now() >= deadline) {
      for (const auto& [pid, i] : running) kill(pid, SIGKILL);
      throw InputError("gave up after " + std::to_string(static_cast<long long>(timeout_s)) +
                       " s with " + std::to_string(running.size()) + " point(s) still running");
    }
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void wait_slurm(const Plan& p, const std::vector<int>& indices, double poll_s, double timeout_s) {
  const auto start = Clock::now();
  auto silent_since = start;
  bool silent = false;
  Tally shown{-1, -1, -1};
  int shown_running = -1, shown_pending = -1;
  for (;;) {
    const SlurmQueue q = slurm_queue(p.job_ids);
    const auto now = Clock::now();
    if (!q.answered) {
      if (!silent) silent_since = now;
      silent = true;
      if (std::chrono::duration<double>(now - silent_since).count() > kControllerSilenceS) {
        throw InputError("the Slurm controller has not answered for " +
                         std::to_string(static_cast<int>(kControllerSilenceS)) + " s (" + q.error +
                         "); " + gather_hint(p));
      }
    } else {
      silent = false;
      const Tally t = tally(p, indices);
      if (t != shown || q.running != shown_running || q.pending != shown_pending) {
        progress_line(t, q.running, q.pending, indices.size());
        shown = t;
        shown_running = q.running;
        shown_pending = q.pending;
      }
      if (q.running + q.pending == 0) break;
    }
    if (std::chrono::duration<double>(now - start).count() > timeout_s) {
      throw InputError("gave up waiting after " +
                       std::to_string(static_cast<long long>(timeout_s)) + " s; " + gather_hint(p));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  // The job has left the queue; its last status files may still be on their way.
  const auto grace_end = Clock::now() + std::chrono::duration<double>(kStatusGraceS);
  while (tally(p, indices).missing > 0 && Clock::now() < grace_end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
}

void gather(const Plan& p) {
  std::vector<json> reports;
  std::vector<std::string> failures;
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const int index = static_cast<int>(k) + 1;
    PointResult r = read_point(p, index);
    if (r.state == State::kOk) {
      reports.push_back(std::move(r.report));
      continue;
    }
    if (r.state == State::kMissing) {
      r.reason = "it ended without an exit status (a time or memory limit of the scheduler?)";
    }
    const std::string log = point_path(p.folder, index, ".log");
    reports.push_back({{"design", p.points[k].design},
                       {"failed",
                        {{"point", index},
                         {"label", p.points[k].label},
                         {"exit_status", r.exit_status >= 0 ? json(r.exit_status) : json()},
                         {"reason", r.reason},
                         {"log", log}}}});
    failures.push_back("point " + std::to_string(index) + " (" + p.points[k].label +
                       "): " + r.reason + "; log " + log);
  }
  write_estimate_outputs(p.outputs, reports);
  print_estimate_summary(p.outputs, reports);
  if (!failures.empty()) {
    for (const std::string& f : failures)
      std::fprintf(stderr, "erp estimate: failed %s\n", f.c_str());
    const std::size_t gathered = p.points.size() - failures.size();
    throw PartialFailure(
        std::to_string(failures.size()) + " of " + std::to_string(p.points.size()) +
        " points failed" +
        (gathered ? " (the other " + std::to_string(gathered) + " are gathered)" : std::string()) +
        "; erp estimate --resume " + p.folder + " runs them again");
  }
}

// Runs or submits `indices`, then waits and gathers unless told not to wait.
void dispatch(Plan& p, const std::vector<int>& indices, const SweepRun& run) {
  clear_points(p, indices);
  if (!p.slurm) {
    run_local(p, indices, run.wait_timeout_s);
    gather(p);
    return;
  }
  const std::string id = slurm_submit(p.folder + "/job.sh", task_list(indices), p.slurm_options,
                                      p.folder + "/points/%4a.log", p.cwd);
  p.job_ids.push_back(id);
  save_plan(p);
  std::fprintf(stderr, "erp estimate: submitted Slurm job %s, %zu array task(s) (%s/job.sh)\n",
               id.c_str(), indices.size(), p.folder.c_str());
  if (!run.wait) {
    std::fprintf(stderr, "erp estimate: not waiting; erp estimate --gather %s gathers it\n",
                 p.folder.c_str());
    return;
  }
  wait_slurm(p, indices, run.poll_s, run.wait_timeout_s);
  gather(p);
}

}  // namespace

std::vector<std::string> point_arguments(const std::vector<std::string>& arguments) {
  static const std::set<std::string> with_value = {
      "--out",    "--csv",    "--html", "--jobs",         "--partition",
      "--time",   "--mem",    "--cpus", "--slurm-arg",    "--sweep-dir",
      "--gather", "--resume", "--poll", "--wait-timeout", "--point"};
  static const std::set<std::string> flags = {"--slurm", "--no-wait"};
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    const std::string name = a.substr(0, a.find('='));
    if (flags.count(name)) continue;
    if (with_value.count(name)) {
      if (name == a) ++i;  // "--out FILE": the value follows
      continue;
    }
    kept.push_back(a);
  }
  return kept;
}

void run_sweep(const std::vector<SweepPoint>& points, const std::string& executable,
               const std::vector<std::string>& task_args, const EstimateOutputs& outputs,
               const SweepRun& run) {
  if (run.slurm) require_slurm();
  Plan p;
  p.folder = fs::absolute(run.folder).lexically_normal().string();
  if (fs::exists(p.folder + "/sweep.json")) {
    throw InputError("'" + p.folder + "' already holds a sweep: --resume it, --gather it, or " +
                     "remove it");
  }
  const bool created = !fs::exists(p.folder);
  std::error_code ec;
  fs::create_directories(p.folder + "/points", ec);
  if (ec) throw InputError("cannot create the sweep folder '" + p.folder + "'");
  p.cwd = fs::current_path().string();
  p.executable = executable;
  p.arguments = task_args;
  p.points = points;
  const auto absolute = [](const std::string& path) {
    return path.empty() ? path : fs::absolute(path).lexically_normal().string();
  };
  p.outputs = {absolute(outputs.json), absolute(outputs.csv), absolute(outputs.html)};
  p.slurm = run.slurm;
  p.jobs = std::max(1, run.jobs);
  p.slurm_options = run.slurm_options;
  std::vector<int> indices;
  for (std::size_t k = 0; k < points.size(); ++k) indices.push_back(static_cast<int>(k) + 1);
  try {
    write_job_script(p);
    save_plan(p);
    if (p.slurm) {
      dispatch(p, indices, run);
      return;
    }
  } catch (const InputError&) {
    // A refused submission leaves nothing behind.
    if (p.job_ids.empty()) {
      if (created) {
        fs::remove_all(p.folder, ec);
      } else {
        fs::remove(p.folder + "/sweep.json", ec);
        fs::remove(p.folder + "/job.sh", ec);
      }
    }
    throw;
  }
  std::fprintf(stderr, "erp estimate: %zu points as %d local process(es) at a time (%s)\n",
               points.size(), p.jobs, p.folder.c_str());
  dispatch(p, indices, run);
}

void gather_sweep(const std::string& folder) {
  const Plan p = load_plan(folder);
  if (p.slurm) {
    const SlurmQueue q = slurm_queue(p.job_ids);
    if (!q.answered) throw InputError("cannot ask Slurm about the sweep's jobs: " + q.error);
    std::vector<int> all;
    for (std::size_t k = 0; k < p.points.size(); ++k) all.push_back(static_cast<int>(k) + 1);
    const Tally t = tally(p, all);
    if (q.running + q.pending > 0 && t.missing > 0) {
      throw InputError(std::to_string(t.missing) + " of " + std::to_string(p.points.size()) +
                       " points have no result yet (" + std::to_string(q.running) + " running, " +
                       std::to_string(q.pending) + " pending); gather again when the job ends");
    }
  }
  gather(p);
}

void resume_sweep(const std::string& folder, const SweepRun& run) {
  Plan p = load_plan(folder);
  if (p.slurm) {
    const SlurmQueue q = slurm_queue(p.job_ids);
    if (!q.answered) throw InputError("cannot ask Slurm about the sweep's jobs: " + q.error);
    if (q.running + q.pending > 0) {
      throw InputError("the sweep's job still has " + std::to_string(q.running) + " running and " +
                       std::to_string(q.pending) + " pending task(s): wait for it to end");
    }
  }
  if (run.jobs > 0) p.jobs = run.jobs;
  std::vector<int> todo;
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const int index = static_cast<int>(k) + 1;
    if (read_point(p, index).state != State::kOk) todo.push_back(index);
  }
  std::fprintf(stderr, "erp estimate: resuming %s: %zu of %zu points to run\n", p.folder.c_str(),
               todo.size(), p.points.size());
  if (todo.empty()) {
    gather(p);
    return;
  }
  dispatch(p, todo, run);
}

}  // namespace erp::app
