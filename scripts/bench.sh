#!/usr/bin/env bash
# Benchmark suite (issue 7): builds the `bench` preset (Release), runs snarc_bench with 5
# repetitions (aggregates only, JSON in build/bench/bench.json), runs the allocation check and
# prints the table of medians and goal ratios of that one run.
#   BENCH_CMAKE_ARGS="-D..."  extra configure arguments (e.g. -DSNARC_SRC_AREAS="plant;mujoco;sim")
#   extra arguments are passed to snarc_bench (e.g. --benchmark_filter=plant)
set -euo pipefail
cd "$(dirname "$0")/.."

# Configure and build the Release benchmarks.
# shellcheck disable=SC2086
cmake --preset bench ${BENCH_CMAKE_ARGS:-}
cmake --build --preset bench

# One run: medians of 5 repetitions.
out=build/bench/bench.json
build/bench/bench/snarc_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json "$@"

# No heap allocation per sample in the simulator loop.
echo
build/bench/bench/snarc_alloc_check

# The table (python3 on PATH may be a pyenv build: use the system one).
echo
/usr/bin/python3 bench/bench_table.py "$out"
