#!/bin/bash
# SPDX-License-Identifier: MIT
# An operability envelope search on a Slurm cluster: every round of the search is one batch on all ranks
# and threads (docs/envelope.md, docs/cluster.md).
#
#   sbatch slurm/envelope.sbatch studies/envelope_lift.toml results/envelope_lift.h5
#
# Edit the #SBATCH lines for your cluster. The search is deterministic, so any ranks x threads split gives
# the same limits; a round is as wide as the open cells' sea states x realisations, so more workers than
# that stand idle in the last rounds (`seacable envelope STUDY --dry-run` prints the runs to expect).
#SBATCH --job-name=seacable-envelope
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2          # ranks per node (one per socket)
#SBATCH --cpus-per-task=16           # worker threads per rank (cores per socket)
#SBATCH --time=04:00:00
#SBATCH --output=%x-%j.log
#SBATCH --requeue                    # a preempted or failed node requeues the job; --resume continues it
#SBATCH --signal=TERM@300            # SIGTERM to the ranks 5 minutes before the time limit
set -euo pipefail

study=${1:?usage: sbatch envelope.sbatch STUDY.toml RESULTS.h5}
results=${2:?usage: sbatch envelope.sbatch STUDY.toml RESULTS.h5}
# Slurm runs a copy of this script from its spool directory, so the program is looked for where the job was
# submitted from (a clone with its build/), then on PATH; SEACABLE names it explicitly.
seacable=${SEACABLE:-${SLURM_SUBMIT_DIR:-.}/build/seacable}
[[ -x $seacable ]] || seacable=$(command -v seacable) ||
  { echo "envelope.sbatch: no seacable program in ${SLURM_SUBMIT_DIR:-.}/build/ or on PATH (set SEACABLE=...)" >&2 && exit 2; }

# One worker thread per allocated core; the rank's driver thread mostly sleeps and needs no core.
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=spread OMP_PLACES=cores

# Slurm sends SIGTERM to the ranks themselves (--signal without B:): no new run starts, the finished rows
# are in RESULTS.h5.journal, and the next submission (or the requeue) replays them with --resume and runs
# only what is missing. srun must not be signalled: it would kill the ranks outright. This shell outlives a
# TERM of its own (scancel, the limit itself) to wait for the ranks and report.
trap 'echo "SIGTERM: waiting for the ranks to stop cleanly"' TERM
srun --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" --kill-on-bad-exit=1 \
  "$seacable" envelope "$study" -o "$results" --resume --threads "$OMP_NUM_THREADS" &
srun_pid=$!
while true; do
  wait "$srun_pid" && status=0 || status=$?
  kill -0 "$srun_pid" 2> /dev/null || break  # a trap interrupted the wait: srun still runs
done

# A finished search has printed its table above (`seacable info RESULTS.h5` prints it again).
if [[ -f "$results.journal" ]]; then
  echo "search not finished: resubmit this job (or scontrol requeue $SLURM_JOB_ID) to continue it"
fi
exit "$status"
