#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The batch templates under a real, one-node Slurm (ctest label `slurm`): a 2-rank study against a serial
# run, a job stopped by its time limit and continued by a resubmission, a job array of slices merged, and
# a 2-rank envelope search and a 2-rank optimisation, each ending with tables identical to the serial run's.
#
#   slurm_cluster.sh SEACABLE_EXECUTABLE SOURCE_DIR
#
# It installs Debian's Slurm when root and missing, starts munged, slurmctld and slurmd with every state
# file, log, socket and pid file under one temporary directory and on free unprivileged ports, and stops
# exactly those processes, by the ids in their pid files, on every exit (success, failure or signal).
# Where Slurm cannot be set up it exits 77, which ctest reports as skipped with the reason printed.
set -euo pipefail

exe=$(readlink -f "${1:?usage: slurm_cluster.sh SEACABLE SOURCE_DIR}")
src=$(readlink -f "${2:?usage: slurm_cluster.sh SEACABLE SOURCE_DIR}")
python=/usr/bin/python3

skip() {
  echo "SKIPPED: $*"
  exit 77
}

# Without a program to run, a template stops at once, says where it looked, and exits 2 (checked outside
# Slurm: it needs none).
nowhere=$(mktemp -d)
for template in run_study envelope; do
  message=$(cd "$nowhere" && env -i PATH=/usr/bin:/bin SLURM_SUBMIT_DIR="$nowhere" \
    bash "$src/slurm/$template.sbatch" s.toml r.h5 2>&1) && status=0 || status=$?
  [[ $status -eq 2 && $message == *"no seacable program in $nowhere/build/ or on PATH"* ]] ||
    { echo "FAIL: $template.sbatch with no program: status $status, '$message'"; rmdir "$nowhere"; exit 1; }
done
rmdir "$nowhere"
echo "ok: a template with no program to run says so and exits 2"

# --- Slurm, munge ----------------------------------------------------------------------------------------
[[ $(id -u) -eq 0 ]] || skip "not root: starting slurmd (which runs jobs as their users) needs root"
packages=(slurmctld slurmd slurm-client slurm-wlm-basic-plugins munge)
if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null || ! command -v munged > /dev/null; then
  command -v apt-get > /dev/null || skip "Slurm is not installed and there is no apt-get to install it"
  echo "installing ${packages[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -qq --no-install-recommends "${packages[@]}" > /dev/null 2>&1 ||
    { apt-get update -qq > /dev/null 2>&1 &&
      apt-get install -y -qq --no-install-recommends "${packages[@]}" > /dev/null 2>&1; } ||
    skip "apt-get could not install ${packages[*]}"
fi
id munge > /dev/null 2>&1 || skip "the munge package left no munge user"

D=$(mktemp -d /tmp/seacable-slurm.XXXXXX)
chmod 755 "$D"
mkdir -p "$D/munge" "$D/state" "$D/spool" "$D/log" "$D/work/build"
started_ok=0

stop_all() {
  local status=$?
  set +e
  # A second TERM (a whole process group signalled twice, as scripts/test's trap and a user's ^C can) must
  # not cut the clean-up short: it would leave the daemons running.
  trap '' TERM INT
  [[ -n ${long_reference:-} ]] && kill "$long_reference" 2> /dev/null  # the reference run, if still running
  if [[ -f $D/slurmctld.pid ]] && command -v scancel > /dev/null; then
    scancel --quiet --full --user=root 2> /dev/null  # our private cluster runs only our jobs
    sleep 1
  fi
  local pids=() f pid
  for f in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munge/munged.pid"; do
    [[ -s $f ]] && pid=$(< "$f") && [[ $pid =~ ^[0-9]+$ ]] && kill -0 "$pid" 2> /dev/null && pids+=("$pid")
  done
  ((${#pids[@]})) && kill -TERM "${pids[@]}" 2> /dev/null
  for _ in $(seq 50); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    ((alive)) || break
    sleep 0.2
  done
  for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && kill -KILL "$pid"; done
  if ((status != 0 && status != 77)); then
    echo "---- logs (kept in $D)"
    tail -n 30 "$D"/log/*.log "$D"/munge/munged.log 2> /dev/null
  else
    rm -rf "$D"
  fi
  exit "$status"
}
trap stop_all EXIT
trap 'exit 143' TERM INT

# munged as the munge user, with its own key, socket, pid, seed and log under $D.
dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$D/munge"
chmod 755 "$D/munge"
chmod 400 "$D/munge/munge.key"
socket=$D/munge/munge.socket
su -s /bin/sh munge -c "munged --force --key-file=$D/munge/munge.key --socket=$socket \
  --pid-file=$D/munge/munged.pid --seed-file=$D/munge/munged.seed --log-file=$D/munge/munged.log" ||
  skip "munged did not start: $(tail -n 3 "$D/munge/munged.log" 2> /dev/null)"
munge --socket="$socket" -n | unmunge --socket="$socket" > /dev/null || skip "munge does not authenticate"

free_port() { "$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host=$(hostname -s)
cpus=$(nproc)
((cpus >= 2)) || skip "one CPU: the 2-rank job needs two"
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [[ $slurmd_port == "$ctld_port" ]]; do slurmd_port=$(free_port); done
cat > "$D/slurm.conf" << EOF
ClusterName=seacable-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=pmix
ReturnToService=2
MailProg=/bin/true
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
KillWait=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
export SLURM_CONF=$D/slurm.conf
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(tail -n 3 "$D/log/slurmctld.log" 2> /dev/null)"
slurmd -f "$SLURM_CONF" || skip "slurmd did not start: $(tail -n 3 "$D/log/slurmd.log" 2> /dev/null)"
for _ in $(seq 60); do
  [[ $(sinfo -h -o %t 2> /dev/null) == idle ]] && break
  sleep 0.5
done
[[ $(sinfo -h -o %t 2> /dev/null) == idle ]] || skip "the node did not come up: $(sinfo 2>&1 | tail -n 1)"
started_ok=1
echo "slurm up: $(sinfo -h -o '%P %D %t %c CPUs')"

# --- the studies -----------------------------------------------------------------------------------------
# The small test study with its RAO path made absolute, in two sizes: 32 runs of 600 s (about 1 s on one
# core) for the ranks and the array; 240 runs of 3600 s (about 45 s on one core) for the time limit: with
# --time=1 --signal=TERM@55 slurmctld sends the signal at its first time-limit check (every 30 s) after
# 5 s, so between 5 and 35 s, when the study has started and not finished.
cd "$D/work"
ln -s "$exe" build/seacable  # submitted from here, the templates find build/seacable in SLURM_SUBMIT_DIR
study_variant() {  # study_variant DURATION REALISATIONS OUT
  sed -e "s#\.\./\.\./\.\./studies/data/#$src/studies/data/#" -e "s/^duration = 120.0/duration = $1/" \
    -e "s/^realisations = 6/realisations = $2/" "$src/tests/data/good/study_small.toml" > "$3"
  grep -q "^duration = $1" "$3" && grep -q "^realisations = $2" "$3" ||
    { echo "FAIL: the test study's duration or realisations line changed; update this script"; exit 1; }
}
study_variant 600.0 8 study.toml
study_variant 3600.0 60 long.toml
# The small envelope test study (2 cells, 25 Hs levels, 4 to 8 realisations: about 60 runs of 100 s, a few
# seconds on one core), its RAO path made absolute.
sed -e "s#\.\./\.\./\.\./studies/data/#$src/studies/data/#" -e "s/^tp = \[10.0\]/tp = [8.0, 10.0]/" \
  "$src/tests/data/good/envelope_small.toml" > envelope.toml
grep -q "^tp = \[8.0, 10.0\]" envelope.toml && grep -q "rao_file = \"$src/" envelope.toml ||
  { echo "FAIL: the envelope test study's tp or rao_file line changed; update this script"; exit 1; }
"$exe" run study.toml -q --threads 1 -o serial.h5 > /dev/null
"$exe" envelope envelope.toml -q --threads 1 -o envelope_serial.h5 > /dev/null
# The shipped buoy optimisation (three cases x 2 starts of COBYLA, runs of 0.03 s), at 8 evaluations per
# start instead of its 40: a few seconds on one core, and still several rounds of every case.
sed -e "s/^max_evaluations = 40$/max_evaluations = 8/" "$src/studies/optimize_buoys.toml" > optimize_buoys.toml
grep -q "^max_evaluations = 8$" optimize_buoys.toml ||
  { echo "FAIL: the buoy optimisation's max_evaluations line changed; update this script"; exit 1; }
"$exe" optimize optimize_buoys.toml -q --threads 1 -o optimize_serial.h5 > /dev/null
# The long reference runs beside the first jobs, which mostly wait; it must be done before its comparison.
"$exe" run long.toml -q --threads 1 -o long_serial.h5 > /dev/null &
long_reference=$!
same_tables() { "$python" "$src/tests/slurm/same_tables.py" "$@"; }
failures=0
check() {  # check NAME COMMAND...: runs it, counts a failure
  if "${@:2}"; then echo "ok: $1"; else echo "FAIL: $1" && failures=$((failures + 1)); fi
}

# 1. run_study.sbatch on 2 ranks x 1 thread.
sbatch --wait --quiet --nodes=1 --ntasks=2 --ntasks-per-node=2 --cpus-per-task=1 --time=10 --output="$D/log/ranks.log" \
  "$src/slurm/run_study.sbatch" study.toml ranks.h5 || true
check "run_study.sbatch, 2 ranks x 1 thread: tables identical to the serial run" same_tables serial.h5 ranks.h5
check "the job ran 2 MPI ranks" grep -q "on 2 rank(s)" "$D/log/ranks.log"

# 2. A job stopped by its time limit (the ranks' TERM 55 s before a 1-minute limit), then resubmitted.
sbatch --wait --quiet --nodes=1 --ntasks=1 --ntasks-per-node=1 --cpus-per-task=1 --time=1 --signal=TERM@55 \
  --output="$D/log/limit.log" "$src/slurm/run_study.sbatch" long.toml limit.h5 || true
check "the time-limit signal stopped the study cleanly, leaving its .partial" \
  grep -q "stopped by a signal" "$D/log/limit.log"
check "the stopped job left no final file" test ! -e limit.h5
info_partial() { "$exe" info limit.h5.partial | grep -q "INCOMPLETE (resume with --resume)"; }
check "seacable info reads the .partial the stopped job left" info_partial
sbatch --wait --quiet --nodes=1 --ntasks=1 --ntasks-per-node=1 --cpus-per-task=2 --time=10 \
  --output="$D/log/resume.log" \
  "$src/slurm/run_study.sbatch" long.toml limit.h5 || true
check "the resubmitted job resumed" grep -q "resuming:" "$D/log/resume.log"
wait "$long_reference" || { echo "FAIL: the long study's reference run failed"; exit 1; }
check "stopped and resumed: tables identical to the serial run" same_tables long_serial.h5 limit.h5

# 3. A job array of 3 slices, merged.
sbatch --wait --quiet --array=1-3 --nodes=1 --ntasks=1 --ntasks-per-node=1 --cpus-per-task=1 --time=10 \
  --output="$D/log/array-%a.log" "$src/slurm/study_array.sbatch" study.toml sliced || true
check "3 slice files" test -f sliced.slice-1-of-3.h5 -a -f sliced.slice-2-of-3.h5 -a -f sliced.slice-3-of-3.h5
"$exe" merge study.toml sliced.slice-*-of-3.h5 -q -o merged.h5 > /dev/null || true
check "study_array.sbatch, 3 slices merged: tables identical to the serial run" same_tables serial.h5 merged.h5

# 4. envelope.sbatch on 2 ranks x 1 thread: the search's rounds split over the ranks.
sbatch --wait --quiet --nodes=1 --ntasks=2 --ntasks-per-node=2 --cpus-per-task=1 --time=10 \
  --output="$D/log/envelope.log" "$src/slurm/envelope.sbatch" envelope.toml envelope_ranks.h5 || true
check "envelope.sbatch, 2 ranks x 1 thread: /envelope tables identical to the serial search" \
  "$python" "$src/tests/slurm/same_group.py" envelope envelope_serial.h5 envelope_ranks.h5
envelope_log() { grep -q "on 2 rank(s)" "$D/log/envelope.log" && grep -q "governing criterion" "$D/log/envelope.log"; }
check "the envelope job ran 2 MPI ranks and printed its table" envelope_log

# 5. optimize.sbatch on 2 ranks x 1 thread: every evaluation's runs split over the ranks.
sbatch --wait --quiet --nodes=1 --ntasks=2 --ntasks-per-node=2 --cpus-per-task=1 --time=10 \
  --output="$D/log/optimize.log" "$src/slurm/optimize.sbatch" optimize_buoys.toml \
  optimize_ranks.h5 || true
check "optimize.sbatch, 2 ranks x 1 thread: /optimization identical to the serial optimisation" \
  "$python" "$src/tests/slurm/same_group.py" optimization optimize_serial.h5 optimize_ranks.h5
check "the optimisation job ran 2 MPI ranks" grep -q "on 2 rank(s)" "$D/log/optimize.log"

if ((failures > 0)); then
  echo "$failures check(s) failed"
  for f in "$D"/log/ranks.log "$D"/log/limit.log "$D"/log/resume.log "$D"/log/array-*.log "$D"/log/envelope.log \
    "$D"/log/optimize.log; do
    echo "---- $f" && tail -n 20 "$f"
  done
  exit 1
fi
echo "slurm: all checks passed"
