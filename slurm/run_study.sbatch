#!/bin/bash
# SPDX-License-Identifier: MIT
# A hybrid MPI x OpenMP study on a Slurm cluster: one rank per socket (or node), one thread per core.
#
#   sbatch slurm/run_study.sbatch studies/quickstart.toml results/quickstart.h5
#
# Edit the #SBATCH lines for your cluster. A run of the study is independent of every other, so any
# ranks x threads split gives the same results; prefer few ranks with many threads (less memory and fewer
# messages), e.g. one rank per socket.
#SBATCH --job-name=seacable-study
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=2          # ranks per node (one per socket)
#SBATCH --cpus-per-task=16           # worker threads per rank (cores per socket)
#SBATCH --time=04:00:00
#SBATCH --output=%x-%j.log
#SBATCH --requeue                    # a preempted or failed node requeues the job; --resume continues it
#SBATCH --signal=B:TERM@300          # SIGTERM to this script 5 minutes before the time limit
set -euo pipefail

study=${1:?usage: sbatch run_study.sbatch STUDY.toml RESULTS.h5}
results=${2:?usage: sbatch run_study.sbatch STUDY.toml RESULTS.h5}
seacable=${SEACABLE:-$(dirname "$0")/../build/seacable}

# One worker thread per allocated core; the rank's driver thread mostly sleeps and needs no core.
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=spread OMP_PLACES=cores

# Forward the time-limit signal to the ranks: each stops starting runs, rank 0 flushes and closes the
# .partial file, and the next submission (or the requeue) continues it with --resume.
trap 'echo "time limit near: stopping the study cleanly"; kill -TERM "$srun_pid" 2>/dev/null' TERM

# --resume continues from results.h5.partial if an earlier job left one, and starts afresh otherwise.
srun --cpus-per-task="$SLURM_CPUS_PER_TASK" --kill-on-bad-exit=1 \
  "$seacable" run "$study" -o "$results" --resume --threads "$OMP_NUM_THREADS" &
srun_pid=$!
wait "$srun_pid" || status=$?
wait "$srun_pid" 2>/dev/null || true
status=${status:-0}

if [[ -f "$results" ]]; then
  "$seacable" info "$results"
elif [[ -f "$results.partial" ]]; then
  echo "study not finished: resubmit this job (or scontrol requeue $SLURM_JOB_ID) to continue it"
fi
exit "$status"
