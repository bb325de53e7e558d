#!/usr/bin/env bash
# A vtr sweep as a SLURM job array, by hand (`vtr sweep SWEEP.yaml --slurm` writes and submits
# a script like this one itself): task I runs shard I of the sweep into one shared directory; a
# last job merges them.
#
#   jobid=$(VTR=$PWD/build/release/apps/vtr sbatch --parsable --array=1-16 \
#             scripts/slurm/vtr_sweep_array.sbatch \
#             scenarios/sweeps/ground_test_fov_noise.yaml /shared/sweeps/fov_noise 16)
#   sbatch --dependency=afterany:$jobid --wrap "$PWD/build/release/apps/vtr collect /shared/sweeps/fov_noise"
#
# With the shard count N as third argument, task I runs shard I/N, so a resubmission may name
# only some tasks (--array=2,4). Without it, the shards are the array's own tasks (N = their
# count): resubmit the whole array. A task that is killed (time limit, pre-emption) loses only its
# unfinished runs, and the resubmitted task resumes where it stopped. The binary: VTR (sbatch
# passes the submission's environment on), else `vtr` on PATH, else build/release/apps/vtr under
# the submission directory. Each task runs --cpus-per-task runs at a time.
#SBATCH --job-name=vtr-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=vtr-sweep-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: sbatch --array=1-N $0 SWEEP.yaml SWEEP_DIR [N]" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
if [ $# -eq 3 ]; then
  count=$3
  shard=$SLURM_ARRAY_TASK_ID
else
  count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
  shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
fi
vtr=${VTR:-$(command -v vtr || true)}
if [ -z "$vtr" ] && [ -x "${SLURM_SUBMIT_DIR:-.}/build/release/apps/vtr" ]; then
  vtr=${SLURM_SUBMIT_DIR:-.}/build/release/apps/vtr
fi
if [ -z "$vtr" ]; then
  echo "vtr_sweep_array.sbatch: no vtr binary: set VTR=/absolute/path/to/vtr when submitting," \
    "put vtr on PATH, or submit from the repository root" >&2
  exit 2
fi
exec "$vtr" sweep "$1" --out "$2" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$count"
