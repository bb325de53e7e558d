// The two batch scripts of a sweep on SLURM (`vtr sweep --slurm`): the job array, whose task I
// runs shard I/N of the sweep into the sweep directory, and the collect job that rebuilds
// results.csv once the array has ended.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vtr {

/// Most tasks of one job array: SLURM's default MaxArraySize (1001) allows task ids up to 1000.
inline constexpr int kMaxSlurmArrayTasks = 1000;

/// Most CPUs per task: a task runs `vtr sweep --jobs $SLURM_CPUS_PER_TASK`, at most 256 runs at
/// once.
inline constexpr int kMaxSlurmCpusPerTask = 256;

/// What the user asks of the cluster (the `--slurm` options of `vtr sweep`).
struct SlurmJobOptions {
  int array_tasks = 0;     ///< tasks (shards) of the array; 0 = one per run, at most 1000
  int cpus_per_task = 1;   ///< CPUs of a task = runs it runs at a time (its `--jobs`)
  int max_running = 0;     ///< most tasks running at once (--array's %M); 0 = no limit
  std::string partition;   ///< empty = the cluster's default partition
  std::string time_limit;  ///< wall-clock limit per task in SLURM's format; empty = the default
  std::vector<std::string> sbatch_args;  ///< further sbatch options, one `#SBATCH` line each
};

/// Where the scripts point (absolute paths, so that a job runs the same from any directory).
struct SlurmSweepPaths {
  std::string vtr_binary;  ///< the `vtr` executable the tasks run
  std::string sweep_file;  ///< the sweep YAML, read again by every task
  std::string sweep_dir;   ///< the shared sweep directory
  std::string sweep_name;  ///< the sweep's name (job names vtr-sweep-NAME, vtr-collect-NAME)
};

/// Checks every option before anything is written; throws InputError naming the option (exit 2):
/// --array, --cpus-per-task and --max-running out of range, a --time that is not one of SLURM's
/// formats (MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS, UNLIMITED), a --partition that is not
/// a list of names (A-Z a-z 0-9 _ . -, not starting with - or .), an --sbatch-arg that is not an
/// option, that sets what vtr sets itself (array, dependency, output, job name, CPUs, partition,
/// time; also as a prefix or a bundled short letter), that would keep sbatch from answering with
/// a job id (--wait, --test-only, --help, --usage, --version) or send the jobs to another
/// cluster (--clusters), or that a `#SBATCH` line cannot
/// hold (a newline, a quote, a backslash, or a space outside --key=value).
void validate_slurm_options(const SlurmJobOptions& options);

/// Checks that a path can be written into a script and a `#SBATCH` line (no newline, double
/// quote or backslash); throws InputError naming `key`.
void validate_slurm_path(const std::string& path, const std::string& key);

/// Tasks of the array for a sweep of `runs` runs: --array, at most one per run; by default one
/// per run up to kMaxSlurmArrayTasks.
int slurm_array_tasks(const SlurmJobOptions& options, std::size_t runs);

/// The sbatch options vtr sets for the array job, one word each: job name vtr-sweep-NAME, the
/// log DIR/slurm/logs/array-JOB_TASK.log ('%' of DIR doubled), the CPUs per task, then the
/// partition and time when given and every --sbatch-arg. They are the script's `#SBATCH` lines and
/// are given on sbatch's command line too, which outranks SBATCH_* variables of the environment.
std::vector<std::string> slurm_array_directives(const SlurmSweepPaths& paths,
                                                const SlurmJobOptions& options);

/// The same for the collect job: vtr-collect-NAME, DIR/slurm/logs/collect-JOB.log, one CPU, the
/// partition, time and --sbatch-args.
std::vector<std::string> slurm_collect_directives(const SlurmSweepPaths& paths,
                                                  const SlurmJobOptions& options);

/// The array job's script: slurm_array_directives as `#SBATCH` lines, then task I of `tasks` runs
/// `vtr sweep FILE --out DIR --shard I/tasks --jobs $SLURM_CPUS_PER_TASK`.
std::string slurm_array_script(const SlurmSweepPaths& paths, const SlurmJobOptions& options,
                               int tasks);

/// The collect job's script: slurm_collect_directives as `#SBATCH` lines, then `vtr collect DIR`.
std::string slurm_collect_script(const SlurmSweepPaths& paths, const SlurmJobOptions& options);

/// SLURM's --array syntax for sorted, distinct task ids: {1,2,3,5,7,8} -> "1-3,5,7-8".
std::string slurm_array_ranges(const std::vector<int>& tasks);

/// The --array value: the ranges, then "%M" when at most M tasks may run at once (M > 0).
std::string slurm_array_value(const std::vector<int>& tasks, int max_running);

/// The tasks (1-based, ascending) of `tasks` shards that hold at least one of the run indices
/// `runs` (run i belongs to shard i % tasks + 1, as in_shard says).
std::vector<int> shards_holding(const std::vector<std::size_t>& runs, int tasks);

/// A string as one word for bash: in single quotes, each ' written as '\''.
std::string shell_quoted(const std::string& text);

}  // namespace vtr
