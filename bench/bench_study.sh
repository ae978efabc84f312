#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue 5's driver benchmarks on this machine: the quickstart study and a 2,000-run study with 1 and 2
# threads and with 1 and 2 ranks, and scheduler throughput with empty runs on 8 oversubscribed ranks.
# Usage: bench/bench_study.sh [build-dir]   (prints one table; parallel efficiency = rate / (cores x rate 1x1))
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bench="${1:-$root/build}/bench/bench_study"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
quick="$root/studies/quickstart.toml"
small="$root/tests/data/good/study_small.toml"
"$bench" --study "$quick" --threads 1
export SEACABLE_BENCH_NO_HEADER=1
"$bench" --study "$quick" --threads 2
mpirun -np 2 "$bench" --study "$quick" --threads 1
"$bench" --study "$small" --realisations 500 --threads 1
"$bench" --study "$small" --realisations 500 --threads 2
mpirun -np 2 "$bench" --study "$small" --realisations 500 --threads 1
"$bench" --tiny 200000 --threads 1
mpirun -np 8 "$bench" --tiny 200000 --threads 1
