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
#SBATCH --signal=TERM@300            # SIGTERM to the ranks 5 minutes before the time limit
set -euo pipefail

study=${1:?usage: sbatch run_study.sbatch STUDY.toml RESULTS.h5}
results=${2:?usage: sbatch run_study.sbatch STUDY.toml RESULTS.h5}
# Slurm runs a copy of this script from its spool directory, so the program is looked for where the job was
# submitted from (a clone with its build/), then on PATH; SEACABLE names it explicitly.
seacable=${SEACABLE:-${SLURM_SUBMIT_DIR:-.}/build/seacable}
[[ -x $seacable ]] || seacable=$(command -v seacable) ||
  { echo "run_study.sbatch: no seacable program in ${SLURM_SUBMIT_DIR:-.}/build/ or on PATH (set SEACABLE=...)" >&2 && exit 2; }

# One worker thread per allocated core; the rank's driver thread mostly sleeps and needs no core.
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=spread OMP_PLACES=cores

# Slurm sends SIGTERM to the ranks themselves (--signal without B:): each stops starting runs, rank 0 flushes
# and closes the .partial file, and the next submission (or the requeue) continues it with --resume. srun
# must not be signalled: it would kill the ranks outright. This shell outlives a TERM of its own (scancel,
# the limit itself) to wait for the ranks and report.
trap 'echo "SIGTERM: waiting for the ranks to stop cleanly"' TERM
srun --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" --kill-on-bad-exit=1 \
  "$seacable" run "$study" -o "$results" --resume --threads "$OMP_NUM_THREADS" &
srun_pid=$!
while true; do
  wait "$srun_pid" && status=0 || status=$?
  kill -0 "$srun_pid" 2> /dev/null || break  # a trap interrupted the wait: srun still runs
done

if [[ -f "$results" ]]; then
  "$seacable" info "$results"
elif [[ -f "$results.partial" ]]; then
  echo "study not finished: resubmit this job (or scontrol requeue $SLURM_JOB_ID) to continue it"
fi
exit "$status"
