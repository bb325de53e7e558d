// `vtr sweep` and `vtr collect`.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "engine/sweep/slurm_job_scripts.h"
#include "engine/sweep/sweep_plan.h"

namespace vtr {

/// Options of `vtr sweep`.
struct SweepCommand {
  std::string sweep_file;         ///< the sweep YAML
  std::string out_dir;            ///< empty = sweeps/NAME
  int jobs = 1;                   ///< parallel runs
  std::string shard;              ///< "I/N" (1-based); empty = the whole sweep
  bool slurm = false;             ///< submit to SLURM as a job array and a collect job instead
  SlurmJobOptions slurm_options;  ///< the --slurm options (tasks, CPUs, partition, time, extra)
  bool dry_run = false;           ///< with --slurm: write the scripts, submit nothing
};

/// `vtr sweep`: expands, validates every run, runs the missing ones; prints the results path.
/// Exit code 0 when every run of the shard is complete, 1 when some failed, 130 when stopped.
int sweep_command(const SweepCommand& command, const std::atomic<bool>& stop);

/// `vtr collect DIR [SHARD_DIR...]`: copies complete runs of other shard directories into DIR
/// and rebuilds DIR/results.csv from every complete run; prints its path.
int collect_command(const std::string& sweep_dir, const std::vector<std::string>& shard_dirs);

/// The sweep file's plan, every run's scenario loaded once so that a bad axis path or value fails
/// before anything runs (InputError naming the sweep file and the axis line).
SweepPlan load_and_validate_sweep(const std::string& sweep_file);

/// The sweep directory: `out_dir`, or sweeps/NAME when empty. Throws InputError naming --out when
/// it holds another sweep (by name).
std::string sweep_directory(const SweepPlan& plan, const std::string& out_dir);

/// The path of the running vtr executable (/proc/self/exe). Throws runtime_error when unknown.
std::string self_executable();

/// Parses "I/N" (1 <= I <= N). Throws InputError naming --shard.
void parse_shard(const std::string& text, int& shard, int& count);

}  // namespace vtr
