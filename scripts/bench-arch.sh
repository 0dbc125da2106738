#!/usr/bin/env bash
# The baseline (SSE2) build against the AVX2/FMA build (SNARC_HOST_ARCH=x86-64-v3), side by
# side in one run (issue 17; not CI): the controller steps, the 2- and 6-DOF mj_step they are
# measured against, and the 20 s closed loop. Then the check that both builds give the same
# output files for a 20 s compare (scalar step), and by how much they differ with --vector-step
# (FMA in exp's polynomial in the x86-64-v3 build).
#
#   cmake --preset bench && cmake --build --preset bench --target snarc_bench snarc
#   cmake --preset bench-v3 && cmake --build --preset bench-v3 --target snarc_bench snarc
#   scripts/bench-arch.sh [REPETITIONS]        (default 5)
#
# Prints, per benchmark and build, the median CPU time of each of two alternating rounds
# (A B A B: a drift of a shared machine shows as a difference between the rounds), and the
# ratios the issue's goals are stated in, computed within one build and round.
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
base=build/bench/bench/snarc_bench
v3=build/bench-v3/bench/snarc_bench
for b in "$base" "$v3"; do [ -x "$b" ] || { echo "bench-arch: $b not built (see the header)" >&2; exit 2; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/nobin"
filter='^(controller_step(_vec)?/(float|double)/N(2|6)/L64|plant_step/mujoco(2|6)_mjstep_rk4|closed_loop_20s/analytic_warm(_vector)?)$'
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); load: $(cut -d' ' -f1-3 /proc/loadavg)"
for round in 1 2; do
  for tag in base v3; do
    bin=$base
    [ "$tag" = v3 ] && bin=$v3
    "$bin" --benchmark_filter="$filter" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
      --benchmark_format=json > "$work/$tag$round.json" 2> /dev/null
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
def medians(path):
    d = json.load(open(path))
    out = {}
    for b in d["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            out[b["run_name"]] = b["cpu_time"] * scale
    return out
runs = {f"{t}{r}": medians(f"{work}/{t}{r}.json") for t in ("base", "v3") for r in (1, 2)}
names = sorted(runs["base1"])
print("\n| benchmark (median CPU ns) | baseline r1 | baseline r2 | x86-64-v3 r1 | x86-64-v3 r2 |")
print("|---|---:|---:|---:|---:|")
for n in names:
    print(f"| {n} | " + " | ".join(f"{runs[k].get(n, float('nan')):.0f}" for k in ("base1", "base2", "v31", "v32")) + " |")
print("\n| ratio | baseline r1 | baseline r2 | x86-64-v3 r1 | x86-64-v3 r2 | goal |")
print("|---|---:|---:|---:|---:|---|")
def row(label, f, goal):
    vals = []
    for k in ("base1", "base2", "v31", "v32"):
        try:
            vals.append(f"{f(runs[k]):.3g}")
        except KeyError:
            vals.append("-")
    print(f"| {label} | " + " | ".join(vals) + f" | {goal} |")
row("mj_step 2-DOF / vector float N2 L64", lambda r: r["plant_step/mujoco2_mjstep_rk4"] / r["controller_step_vec/float/N2/L64"], ">= 20")
row("mj_step 6-DOF / vector float N6 L64", lambda r: r["plant_step/mujoco6_mjstep_rk4"] / r["controller_step_vec/float/N6/L64"], ">= 20")
row("vector double / float, N2 L64", lambda r: r["controller_step_vec/double/N2/L64"] / r["controller_step_vec/float/N2/L64"], "<= 1.5")
row("vector double / float, N6 L64", lambda r: r["controller_step_vec/double/N6/L64"] / r["controller_step_vec/float/N6/L64"], "<= 1.5")
row("20 s closed loop, warm + vector: x real time", lambda r: 20e9 / r["closed_loop_20s/analytic_warm_vector"], ">= 1000")
PY

echo
echo "## Same output from both builds (20 s paper compare, scalar and --vector-step)"
for flag in "" "--vector-step"; do
  for tag in bench bench-v3; do
    PATH="$work/nobin" "build/$tag/bin/snarc" compare builtin:paper_scara --set timing.duration=20 $flag \
      -o "$work/out_${tag}${flag}" > /dev/null 2>&1
  done
  if diff -r -q "$work/out_bench${flag}" "$work/out_bench-v3${flag}" > "$work/diff.txt"; then
    echo "compare ${flag:-(scalar)}: every output file identical"
  else
    # The vector step fuses exp's polynomial where the target has FMA (vector_math.hpp): its
    # results may differ in the last bits between the builds. Show by how much.
    echo "compare ${flag:-(scalar)}: $(wc -l < "$work/diff.txt") files differ; worst relative difference of indices.json:"
    /usr/bin/python3 - "$work/out_bench${flag}/indices.json" "$work/out_bench-v3${flag}/indices.json" <<'PY'
import json, sys
def numbers(v, path=""):
    if isinstance(v, dict):
        for k, x in v.items(): yield from numbers(x, f"{path}.{k}")
    elif isinstance(v, list):
        for i, x in enumerate(v): yield from numbers(x, f"{path}[{i}]")
    elif isinstance(v, (int, float)) and not isinstance(v, bool):
        yield path, float(v)
a = dict(numbers(json.load(open(sys.argv[1]))))
b = dict(numbers(json.load(open(sys.argv[2]))))
worst, where = 0.0, "-"
for k in a.keys() & b.keys():
    d = abs(a[k] - b[k]) / max(abs(a[k]), abs(b[k]), 1e-300) if a[k] != b[k] else 0.0
    if d > worst: worst, where = d, k
print(f"  {worst:.3g} ({where}); {len(a.keys() ^ b.keys())} keys in only one file")
PY
  fi
done
