#!/bin/bash
# SPDX-License-Identifier: MIT
# A design optimisation on a Slurm cluster: one rank per socket (or node), one thread per core; every
# evaluation of every start is spread over all of them (docs/optimization.md).
#
#   sbatch slurm/optimize.sbatch studies/optimize_compensator.toml results/compensator_opt.h5
#
# Edit the #SBATCH lines for your cluster. The optimisation is identical on any ranks x threads; with S
# starts a batch is S x sea states x realisations runs, so size the allocation to about that many cores.
#SBATCH --job-name=seacable-optimize
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2          # ranks per node (one per socket)
#SBATCH --cpus-per-task=16           # worker threads per rank (cores per socket)
#SBATCH --time=04:00:00
#SBATCH --output=%x-%j.log
#SBATCH --requeue                    # a preempted or failed node requeues the job; --resume continues it
#SBATCH --signal=TERM@300            # SIGTERM to the ranks 5 minutes before the time limit
set -euo pipefail

study=${1:?usage: sbatch optimize.sbatch STUDY.toml RESULTS.h5}
results=${2:?usage: sbatch optimize.sbatch STUDY.toml RESULTS.h5}
# As run_study.sbatch: the program where the job was submitted from (build/), then on PATH, or SEACABLE.
seacable=${SEACABLE:-${SLURM_SUBMIT_DIR:-.}/build/seacable}
[[ -x $seacable ]] || seacable=$(command -v seacable) ||
  { echo "optimize.sbatch: no seacable program in ${SLURM_SUBMIT_DIR:-.}/build/ or on PATH (set SEACABLE=...)" >&2 && exit 2; }

export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=spread OMP_PLACES=cores

# Slurm signals the ranks themselves: they stop starting runs and return, the finished runs are in
# RESULTS.journal, and the next submission (or the requeue) replays it with --resume (the optimisation is
# deterministic: it takes the same steps and runs only what is missing).
trap 'echo "SIGTERM: waiting for the ranks to stop cleanly"' TERM
srun --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" --kill-on-bad-exit=1 \
  "$seacable" optimize "$study" -o "$results" --resume --threads "$OMP_NUM_THREADS" &
srun_pid=$!
while true; do
  wait "$srun_pid" && status=0 || status=$?
  kill -0 "$srun_pid" 2> /dev/null || break  # a trap interrupted the wait: srun still runs
done

if [[ -f "$results" ]]; then
  "$seacable" info "$results"
elif [[ -f "$results.journal" ]]; then
  echo "optimisation not finished: resubmit this job (or scontrol requeue $SLURM_JOB_ID) to continue it"
fi
exit "$status"
