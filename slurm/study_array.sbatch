#!/bin/bash
# SPDX-License-Identifier: MIT
# A study too big for one allocation, as a job array: each array task runs one slice of the plan into its
# own file, and `seacable merge` joins the slices when all are done (docs/cluster.md).
#
#   sbatch --array=1-8 slurm/study_array.sbatch studies/my_study.toml results/my_study
#     -> results/my_study.slice-1-of-8.h5 ... results/my_study.slice-8-of-8.h5, then
#   build/seacable merge studies/my_study.toml results/my_study.slice-*-of-8.h5 -o results/my_study.h5
#   (or submit the merge as a job that waits for the array: sbatch --dependency=afterok:<array job id> ...)
#
# Any contiguous --array range works (1-8, 0-7): slice K of N is the task's place in the range. A task that
# hits its time limit leaves its slice's .partial; resubmit the same array (or only that task, with
# --array=K) and it continues with --resume. Edit the #SBATCH lines for your cluster.
#SBATCH --job-name=seacable-array
#SBATCH --nodes=1
#SBATCH --ntasks=1                   # ranks per task: one rank with many threads is usually best
#SBATCH --cpus-per-task=16           # worker threads
#SBATCH --time=04:00:00
#SBATCH --output=%x-%A_%a.log
#SBATCH --requeue
#SBATCH --signal=TERM@300            # SIGTERM to the ranks 5 minutes before the time limit
set -euo pipefail

study=${1:?usage: sbatch --array=1-N study_array.sbatch STUDY.toml RESULTS_PREFIX}
prefix=${2:?usage: sbatch --array=1-N study_array.sbatch STUDY.toml RESULTS_PREFIX}
if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "study_array.sbatch: not an array task: submit it with --array=1-N" >&2
  exit 2
fi
# Slurm runs a copy of this script from its spool directory, so the program is looked for where the job was
# submitted from (a clone with its build/), then on PATH; SEACABLE names it explicitly.
seacable=${SEACABLE:-${SLURM_SUBMIT_DIR:-.}/build/seacable}
[[ -x $seacable ]] || seacable=$(command -v seacable) ||
  { echo "study_array.sbatch: no seacable program in ${SLURM_SUBMIT_DIR:-.}/build/ or on PATH (set SEACABLE=...)" >&2 && exit 2; }

slice=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
slices=$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))
results="$prefix.slice-$slice-of-$slices.h5"

export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=spread OMP_PLACES=cores

# Slurm sends SIGTERM to the ranks themselves (--signal without B:): each stops starting runs, rank 0 flushes
# and closes the .partial file, and the next submission (or the requeue) continues it with --resume. srun
# must not be signalled: it would kill the ranks outright. This shell outlives a TERM of its own (scancel,
# the limit itself) to wait for the ranks and report.
trap 'echo "SIGTERM: waiting for the ranks to stop cleanly"' TERM
srun --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" --kill-on-bad-exit=1 \
  "$seacable" run "$study" -o "$results" --slice "$slice/$slices" --resume --threads "$OMP_NUM_THREADS" &
srun_pid=$!
while true; do
  wait "$srun_pid" && status=0 || status=$?
  kill -0 "$srun_pid" 2> /dev/null || break  # a trap interrupted the wait: srun still runs
done
[[ -f "$results" ]] && "$seacable" info "$results"
exit "$status"
