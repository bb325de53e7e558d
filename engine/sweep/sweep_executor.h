// Running the runs of a sweep: one `vtr run` process per run, N at a time, resuming by default.
#pragma once

#include <atomic>
#include <string>

#include "engine/sweep/sweep_plan.h"

namespace vtr {

/// How to run a sweep.
struct SweepOptions {
  std::string sweep_dir;                    ///< output directory (runs/ID below it)
  std::string vtr_binary;                   ///< the `vtr` executable that runs each run
  int jobs = 1;                             ///< runs in parallel (processes)
  int shard = 1;                            ///< this shard, 1-based
  int shard_count = 1;                      ///< shards in all
  bool progress_bar = false;                ///< draw a bar (stderr is a TTY) instead of plain lines
  const std::atomic<bool>* stop = nullptr;  ///< set by SIGINT/SIGTERM: stop starting runs,
                                            ///< ask running ones to stop, wait for them
};

/// What happened.
struct SweepTally {
  std::size_t in_shard = 0;  ///< runs of this shard
  std::size_t skipped = 0;   ///< already complete before this call
  std::size_t ran = 0;       ///< completed by this call
  std::size_t failed = 0;    ///< runs that ended without a complete summary (see their vtr.log)
  bool interrupted = false;  ///< stopped by the stop flag
};

/// Runs every incomplete run of the shard. A run counts as done only when its summary.json is
/// complete (run_is_complete); an incomplete run directory is cleared and run again. Children
/// die with the sweep (PR_SET_PDEATHSIG), so a killed sweep leaves no orphan writing a run.
/// Writes manifest.json and sweep.resolved.yaml first and the results table last
/// (results.csv, or results.shard-I-of-N.csv for a shard).
SweepTally execute_sweep(const SweepPlan& plan, const SweepOptions& options);

/// File name of a shard's results table ("results.csv" when there is one shard).
std::string shard_results_name(int shard, int shard_count);

}  // namespace vtr
