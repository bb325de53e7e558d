// `vtr sweep --slurm`: a sweep submitted to SLURM as a job array (task I runs shard I/N into the
// sweep directory) and a collect job that waits for the array and rebuilds results.csv.
#pragma once

#include <atomic>

#include "apps/sweep_commands.h"

namespace vtr {

/// Validates the sweep and the options (exit 2 before anything is written), writes
/// DIR/slurm/array.sbatch and DIR/slurm/collect.sbatch, and submits the array for the shards
/// that hold an incomplete run (all of them the first time, only those on a resubmission) and
/// the collect job with --dependency=afterany on it; prints the job ids and the commands to
/// watch and cancel them, and records the submission in DIR/slurm/submissions.csv. Refuses
/// (exit 2) while jobs of the same sweep directory are still queued or running, and without
/// sbatch on PATH, and while another `vtr sweep --slurm` submits into the same directory. With
/// --dry-run writes the scripts and prints the sbatch commands only. The tasks run the vtr named
/// by VTR at submission, else this one. `stop` (SIGINT, SIGTERM) ends it with exit 130, saying
/// what was submitted.
int sweep_slurm_command(const SweepCommand& command, const std::atomic<bool>& stop);

}  // namespace vtr
