#!/usr/bin/env bash
# A vtr sweep as a SLURM job array: task I of N runs shard I/N of the sweep into one shared
# directory; a last job merges them.
#
#   jobid=$(sbatch --parsable --array=1-16 scripts/slurm/vtr_sweep_array.sbatch \
#             scenarios/sweeps/ground_test_fov_noise.yaml /shared/sweeps/fov_noise)
#   sbatch --dependency=afterany:$jobid --wrap \
#       "build/release/apps/vtr collect /shared/sweeps/fov_noise"
#
# A task that is killed (time limit, pre-emption) loses only its unfinished runs: resubmitting the
# same array resumes every shard where it stopped. VTR (default build/release/apps/vtr) names the
# binary; each task runs --cpus-per-task runs at a time.
#SBATCH --job-name=vtr-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=vtr-sweep-%A_%a.log
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=1-N $0 SWEEP.yaml SWEEP_DIR" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
vtr=${VTR:-build/release/apps/vtr}
exec "$vtr" sweep "$1" --out "$2" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$count"
