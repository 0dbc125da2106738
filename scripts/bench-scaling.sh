#!/usr/bin/env bash
# Thread and MPI scaling of a study, and what the machine itself allows (issue 13; not CI).
# Run it on an otherwise idle machine: wall-time ratios mean nothing under load.
#
#   scripts/bench-scaling.sh [RUNS] [PAIR_RUNS]      (defaults 200 and 30)
#
# 1. `snarc montecarlo --runs RUNS` of the default study (the paper scenario, 60 s draws, its
#    own uncertainty) with 2 threads, `mpirun -np 2` x 1 thread, 1 thread, then again 2 threads
#    and mpirun (alternating, so a drift of the machine shows); the outputs must be identical.
# 2. The machine's own scaling: the same single-thread study (PAIR_RUNS draws, seed 1) alone,
#    then while a second single-thread process runs another study beside it the whole time. If the pair's copy
#    takes longer than the lone one, two busy cores slow each other down (shared physical core
#    or host), and no engine can scale past 2 x alone / pair.
# Environment: SNARC (binary, default build/release/bin/snarc).
set -euo pipefail
snarc=$(realpath "${SNARC:-build/release/bin/snarc}")
runs=${1:-200}
pair_runs=${2:-30}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mpi=(mpirun --allow-run-as-root --oversubscribe)
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "## $runs draws of the default study"
echo "| run | wall s | CPU s | load after |"
echo "|---|---:|---:|---:|"
for cfg in t2a mpi2a t1 t2b mpi2b; do
  case $cfg in
    t1) cmd=("$snarc" montecarlo --runs "$runs" --threads 1 -o "o_$cfg") ;;
    t2*) cmd=("$snarc" montecarlo --runs "$runs" --threads 2 -o "o_$cfg") ;;
    mpi2*) cmd=("${mpi[@]}" -np 2 "$snarc" montecarlo --runs "$runs" --threads 1 -o "o_$cfg") ;;
  esac
  /usr/bin/time -f "%e %U %S" -o t.txt "${cmd[@]}" > /dev/null 2> "err_$cfg"
  read -r w u s < <(tail -1 t.txt)
  printf '| %s | %.1f | %.1f | %s |\n' "$cfg" "$w" "$(echo "$u + $s" | bc)" "$(cut -d' ' -f1 /proc/loadavg)"
done
for c in t2a mpi2a t2b mpi2b; do
  cmp -s o_t1/montecarlo.csv "o_$c/montecarlo.csv" || { echo "bench-scaling: $c differs from the 1-thread run" >&2; exit 1; }
done
echo "(all five montecarlo.csv identical)"
echo
echo "## The machine: one single-thread study alone, then beside another ($pair_runs draws)"
echo "| run | wall s | CPU s |"
echo "|---|---:|---:|"
/usr/bin/time -f "%e %U %S" -o alone.txt "$snarc" montecarlo --runs "$pair_runs" --threads 1 --seed 1 > /dev/null 2>&1
# The other study is longer than the measured one and stopped when it ends, so the measured
# copy never runs alone.
"$snarc" montecarlo --runs 100000 --threads 1 --seed 2 > /dev/null 2>&1 &
other=$!
/usr/bin/time -f "%e %U %S" -o pair.txt "$snarc" montecarlo --runs "$pair_runs" --threads 1 --seed 1 > /dev/null 2>&1
kill -TERM "$other" 2> /dev/null || true
wait "$other" || true
for f in alone pair; do
  read -r w u s < <(tail -1 $f.txt)
  printf '| seed 1, %s | %.1f | %.1f |\n' "$f" "$w" "$(echo "$u + $s" | bc)"
done
