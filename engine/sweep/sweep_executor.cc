#include "engine/sweep/sweep_executor.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>

#include "engine/atomic_file.h"
#include "engine/sweep/progress_meter.h"
#include "engine/sweep/sweep_record.h"

namespace vtr {
namespace {

// Starts `vtr run` for one run with its output in RUN_DIR/vtr.log; returns the child's pid.
pid_t start_run(const SweepPlan& plan, const SweepRun& run, const SweepOptions& options) {
  const std::string run_dir = options.sweep_dir + "/" + run.dir();
  std::error_code ec;
  std::filesystem::remove_all(run_dir, ec);  // an incomplete run starts over from nothing
  std::filesystem::create_directories(run_dir);
  std::vector<std::string> args = {options.vtr_binary, "run", plan.spec.scenario_path, "--out",
                                   run_dir};
  if (run.seed) args.insert(args.end(), {"--seed", std::to_string(*run.seed)});
  for (const std::string& setting : run.overrides(plan.spec))
    args.insert(args.end(), {"--set", setting});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = run_dir + "/vtr.log";
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a run: ") + std::strerror(errno));
  if (pid == 0) {
    // The child: die with the sweep, write to the log, become `vtr run`.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    execv(argv[0], argv.data());  // caught signals revert to their defaults across exec
    _exit(127);
  }
  return pid;
}

}  // namespace

std::string shard_results_name(int shard, int shard_count) {
  if (shard_count == 1) return "results.csv";
  return "results.shard-" + std::to_string(shard) + "-of-" + std::to_string(shard_count) + ".csv";
}

SweepTally execute_sweep(const SweepPlan& plan, const SweepOptions& options) {
  std::filesystem::create_directories(options.sweep_dir + "/runs");
  write_sweep_manifest(plan, options.sweep_dir);
  SweepTally tally;
  std::vector<std::size_t> shard_runs, queue;
  for (const SweepRun& run : plan.runs) {
    if (!in_shard(run.index, options.shard, options.shard_count)) continue;
    shard_runs.push_back(run.index);
    if (run_is_complete(options.sweep_dir + "/" + run.dir()))
      ++tally.skipped;
    else
      queue.push_back(run.index);
  }
  tally.in_shard = shard_runs.size();
  ProgressMeter meter(std::cerr, "runs", tally.in_shard, options.progress_bar);
  auto note = [&tally]() {
    std::string text = std::to_string(tally.skipped) + " already done";
    if (tally.failed > 0) text += ", " + std::to_string(tally.failed) + " failed";
    return text;
  };
  meter.update(tally.skipped, note());

  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool asked_to_stop = false;
  const int jobs = std::max(1, options.jobs);
  while (next < queue.size() || !running.empty()) {
    const bool stopping = options.stop != nullptr && options.stop->load();
    if (stopping && !asked_to_stop) {
      asked_to_stop = true;
      tally.interrupted = true;
      for (const auto& [pid, index] : running) kill(pid, SIGTERM);
    }
    while (!stopping && next < queue.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t index = queue[next++];
      running[start_run(plan, plan.runs[index], options)] = index;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    if (pid < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepRun& run = plan.runs[it->second];
    running.erase(it);
    if (run_is_complete(options.sweep_dir + "/" + run.dir())) {
      ++tally.ran;
    } else if (!asked_to_stop) {
      ++tally.failed;
      const std::string how = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                                : "signal " + std::to_string(WTERMSIG(status));
      std::cerr << "vtr sweep: run " << run.index << " (" << run.dir() << ") did not finish ("
                << how << "); see " << options.sweep_dir << "/" << run.dir() << "/vtr.log\n";
    }
    meter.update(tally.skipped + tally.ran, note());
  }
  meter.finish();
  write_file_atomic(
      options.sweep_dir + "/" + shard_results_name(options.shard, options.shard_count),
      csv_text(sweep_results(plan, options.sweep_dir, shard_runs)));
  return tally;
}

}  // namespace vtr
