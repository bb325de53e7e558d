#include "apps/sweep_slurm_command.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "engine/atomic_file.h"
#include "engine/csv_table.h"
#include "engine/input_error.h"
#include "engine/stop_request.h"
#include "engine/sweep/run_program.h"
#include "engine/sweep/slurm_client.h"
#include "engine/sweep/sweep_record.h"

namespace vtr {
namespace {

namespace fs = std::filesystem;

std::string absolute_path(const std::string& path) {
  return fs::weakly_canonical(fs::absolute(path)).string();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void write_script(const std::string& path, const std::string& text) {
  write_file_atomic(path, text);
  ::chmod(path.c_str(), 0755);  // sbatch does not need it; running one by hand does
}

// Refuses to submit while jobs of this sweep directory have not ended: their tasks would run
// the same runs as the new ones, each clearing the other's run directories.
void refuse_if_queued(const std::string& squeue, const std::vector<std::string>& scripts) {
  const std::vector<QueuedJob> queued = queued_jobs_of(squeue, scripts);
  if (queued.empty()) return;
  std::string listed, ids, cancel;
  std::vector<std::string> seen;  // job ids: "123" of "123_4" and "123_[5-8]"
  for (const QueuedJob& job : queued) {
    listed += (listed.empty() ? "" : ", ") + job.id + " (" + job.state + ")";
    const std::string id = job.id.substr(0, job.id.find('_'));
    if (std::find(seen.begin(), seen.end(), id) != seen.end()) continue;
    seen.push_back(id);
    ids += (ids.empty() ? "" : ",") + id;
    cancel += (cancel.empty() ? "" : " ") + id;
  }
  throw_option_error("--slurm", "jobs of this sweep directory have not ended: " + listed +
                                    "; wait for them (squeue -j " + ids +
                                    ") or cancel them "
                                    "(scancel " +
                                    cancel + "), then submit again");
}

// Appends one line to DIR/slurm/submissions.csv (rewritten whole, atomically).
void record_submission(const std::string& path, const std::vector<std::string>& row) {
  CsvTable table;
  if (fs::exists(path)) {
    try {
      table = read_csv_file(path);
    } catch (const std::exception&) {
      table = CsvTable{};  // an unreadable record is replaced, not fatal to the submission
    }
  }
  const std::vector<std::string> header = {"submitted_utc", "array_job", "collect_job",
                                           "array",         "tasks",     "runs_to_do"};
  if (table.header != header) table = CsvTable{header, {}};
  table.rows.push_back(row);
  write_file_atomic(path, csv_text(table));
}

// The vtr the tasks run: VTR when set at submission (checked here), else this executable.
std::string task_binary() {
  const char* chosen = std::getenv("VTR");
  if (chosen == nullptr || *chosen == '\0') return self_executable();
  const std::string path = fs::absolute(chosen).lexically_normal().string();
  if (::access(path.c_str(), X_OK) != 0 || fs::is_directory(path))
    throw_option_error("VTR", std::string("'") + chosen +
                                  "' (the environment's VTR, the binary the tasks would run) is "
                                  "not an executable file; unset VTR to use this vtr");
  std::cerr << "vtr sweep: the tasks run " << path << " (VTR)\n";
  return path;
}

// Holds DIR/slurm/submit.lock while one `vtr sweep --slurm` checks the queue and submits, so two
// at once cannot both pass the check.
class SubmitLock {
 public:
  explicit SubmitLock(const std::string& path)
      : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw_option_error("--slurm",
                         "another `vtr sweep --slurm` is submitting this sweep "
                         "directory right now (" +
                             path + " is locked)");
  }
  ~SubmitLock() { ::close(fd_); }
  SubmitLock(const SubmitLock&) = delete;
  SubmitLock& operator=(const SubmitLock&) = delete;

 private:
  int fd_;
};

// An sbatch command line as the dry run prints it: --parsable, `extra` (unquoted: it may hold a
// shell variable), the options, then the script, each word quoted for the shell.
std::string sbatch_line(const std::vector<std::string>& options, const std::string& script,
                        const std::string& extra = "") {
  std::string line = "sbatch --parsable";
  if (!extra.empty()) line += " " + extra;
  for (const std::string& option : options) line += " " + shell_quoted(option);
  return line + " " + shell_quoted(script);
}

// What the command says on stderr about the tasks before it submits.
void describe_tasks(const SweepCommand& command, const SweepPlan& plan, int tasks) {
  const SlurmJobOptions& options = command.slurm_options;
  if (options.array_tasks > tasks)
    std::cerr << "vtr sweep: --array " << options.array_tasks << " is more than the "
              << plan.runs.size() << " runs: " << tasks << " tasks\n";
  const std::size_t most_per_task = (plan.runs.size() + tasks - 1) / tasks;
  if (static_cast<std::size_t>(options.cpus_per_task) > most_per_task)
    std::cerr << "vtr sweep: a task holds at most " << most_per_task << " run"
              << (most_per_task > 1 ? "s" : "") << " and runs one per CPU: --cpus-per-task "
              << options.cpus_per_task << " leaves CPUs idle (--array sets fewer, larger tasks)\n";
}

// The queue check: refuses while jobs of this directory are queued (see refuse_if_queued). A dry
// run goes on with a warning when squeue is missing or cannot reach the cluster.
void check_queue(const std::vector<std::string>& scripts, bool dry_run) {
  const std::string squeue = find_on_path("squeue");
  if (squeue.empty()) {
    std::cerr << "vtr sweep: squeue is not on PATH: cannot check that no earlier job of this "
                 "sweep is still queued\n";
    return;
  }
  try {
    refuse_if_queued(squeue, scripts);
  } catch (const std::runtime_error& e) {
    if (!dry_run || dynamic_cast<const InputError*>(&e) != nullptr) throw;
    std::cerr << "vtr sweep: cannot check the queue (" << e.what() << ")\n";
  }
}

// Every run complete: rebuilds results.csv here (the collect job's work; not in a dry run) and
// submits nothing.
int report_complete(const SweepPlan& plan, const std::string& sweep_dir, bool dry_run) {
  std::vector<std::size_t> all;
  for (const SweepRun& run : plan.runs) all.push_back(run.index);
  const std::string results = sweep_dir + "/results.csv";
  if (!dry_run) write_file_atomic(results, csv_text(sweep_results(plan, sweep_dir, all)));
  std::cout << "nothing to submit: all " << plan.runs.size() << " runs are complete\n"
            << "results: " << results << std::endl;
  return 0;
}

}  // namespace

int sweep_slurm_command(const SweepCommand& command, const std::atomic<bool>& stop) {
  const SlurmJobOptions& options = command.slurm_options;
  validate_slurm_options(options);
  const SweepPlan plan = load_and_validate_sweep(command.sweep_file);
  SlurmSweepPaths paths;
  paths.sweep_dir = absolute_path(sweep_directory(plan, command.out_dir));
  paths.sweep_file = absolute_path(command.sweep_file);
  paths.vtr_binary = task_binary();
  paths.sweep_name = plan.spec.name;
  validate_slurm_path(paths.sweep_dir, "--out");
  validate_slurm_path(paths.sweep_file, "sweep_file");
  validate_slurm_path(paths.vtr_binary, "VTR");
  const std::string sbatch = command.dry_run ? "" : find_on_path("sbatch");
  if (!command.dry_run && sbatch.empty())
    throw_option_error("--slurm",
                       "sbatch is not on PATH: this machine is not a SLURM submit host (install "
                       "slurm-client and its slurm.conf, or log in to one); --dry-run writes the "
                       "scripts without submitting");
  throw_if_stop_requested("preparing the submission");

  const int tasks = slurm_array_tasks(options, plan.runs.size());
  describe_tasks(command, plan, tasks);
  std::vector<std::size_t> to_do;
  for (const SweepRun& run : plan.runs)
    if (!run_is_complete(paths.sweep_dir + "/" + run.dir())) to_do.push_back(run.index);
  const std::vector<int> shards = shards_holding(to_do, tasks);
  const std::string slurm_dir = paths.sweep_dir + "/slurm";
  const std::string array_script = slurm_dir + "/array.sbatch";
  const std::string collect_script = slurm_dir + "/collect.sbatch";
  fs::create_directories(slurm_dir + "/logs");  // sbatch does not make the log directory
  const SubmitLock lock(slurm_dir + "/submit.lock");
  check_queue({array_script, collect_script}, command.dry_run);

  fs::create_directories(paths.sweep_dir + "/runs");
  write_sweep_manifest(plan, paths.sweep_dir);
  write_script(array_script, slurm_array_script(paths, options, tasks));
  write_script(collect_script, slurm_collect_script(paths, options));
  std::cerr << "vtr sweep: " << plan.spec.name << ": " << plan.runs.size() << " runs, "
            << to_do.size() << " to do, in " << tasks << " tasks of " << options.cpus_per_task
            << " CPU" << (options.cpus_per_task > 1 ? "s" : "") << " (scripts in " << slurm_dir
            << ")\n";
  if (shards.empty()) return report_complete(plan, paths.sweep_dir, command.dry_run);
  const std::string array = slurm_array_value(shards, options.max_running);
  const std::string what = "shards " + slurm_array_ranges(shards) + " of " + std::to_string(tasks) +
                           " (" + std::to_string(to_do.size()) + " runs to do)";
  std::vector<std::string> array_options = slurm_array_directives(paths, options);
  array_options.push_back("--array=" + array);
  if (command.dry_run) {
    std::cout << "dry run, nothing submitted: " << what << "\n"
              << "jobid=$(" << sbatch_line(array_options, array_script) << ")\n"
              << sbatch_line(slurm_collect_directives(paths, options), collect_script,
                             "--dependency=afterany:$jobid")
              << std::endl;
    return 0;
  }

  const auto stopped = [&](const std::string& what_then) {
    std::cerr << "vtr: interrupted by a signal " << what_then << std::endl;
    return 130;
  };
  if (stop.load()) return stopped("before submitting: nothing was submitted");
  std::string array_job;
  try {
    array_job = sbatch_submit(sbatch, array_options, array_script, &stop);
  } catch (const std::runtime_error&) {
    if (stop.load())
      return stopped(
          "while sbatch submitted the array; `squeue --me` tells "
          "whether it went in");
    throw;
  }
  const std::string record = slurm_dir + "/submissions.csv";
  const std::string what_to_do = "the array job " + array_job + " is submitted: run `vtr collect " +
                                 paths.sweep_dir + "` once it has ended, or `scancel " + array_job +
                                 "`";
  std::vector<std::string> row = {
      utc_now(), array_job, "", array, std::to_string(tasks), std::to_string(to_do.size())};
  std::vector<std::string> collect_options = slurm_collect_directives(paths, options);
  collect_options.push_back("--dependency=afterany:" + array_job);
  try {
    if (stop.load()) throw StopRequested("submitting");
    row[2] = sbatch_submit(sbatch, collect_options, collect_script, &stop);
  } catch (const std::runtime_error& e) {
    record_submission(record, row);
    if (stop.load())
      return stopped("before the collect job was submitted (`squeue --me` tells if it went in); " +
                     what_to_do);
    throw std::runtime_error(std::string(e.what()) + "; " + what_to_do);
  }
  record_submission(record, row);
  const std::string& collect_job = row[2];
  std::cout << "array job " << array_job << ": " << what << "\n"
            << "collect job " << collect_job << ": vtr collect " << paths.sweep_dir
            << ", once the array has ended\n"
            << "watch: squeue -j " << array_job << "," << collect_job << "\n"
            << "cancel: scancel " << array_job << " " << collect_job << "\n"
            << "results: " << paths.sweep_dir << "/results.csv" << std::endl;
  return 0;
}

}  // namespace vtr
