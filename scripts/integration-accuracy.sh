#!/usr/bin/env bash
# Integration accuracy against the plant step (issue 17, point 1; not CI). For each plant step H,
# `snarc compare` of a scenario (every controller) against the same compare at a fine reference
# step, and the worst relative difference over every index of indices.json (per joint, the
# terms and the task indices; an index whose reference is 0 counts by its absolute value).
# Two fidelities: "smooth" (PWM quantisation off, encoder at 2^40 counts per revolution, so a
# difference of 1e-12 rad cannot flip a count and the comparison measures the integrator) and
# "shipped" (the scenario as it is: quantised, so counts can flip and the runs then differ by
# the quantisation's own size). CPU time (user + sys, GNU time) of each compare is printed; the
# figures are skipped (PATH without gnuplot) so that it is the simulation's.
#
#   scripts/integration-accuracy.sh [SCENARIO] [DURATION] [STEPS] [REF]
#   defaults: builtin:paper_scara 20 "2e-5 5e-5 1e-4 2e-4 5e-4 1e-3" 1e-5
# A step H is an RK4 plant_step, or dopri5:TOL[:HMAX] for the error-controlled integrator at
# tolerance TOL with steps of at most HMAX (default 1e-3 s, one sample). The reference is RK4.
# Environment: SNARC (binary, default build/release/bin/snarc), JOINTS (joint count, default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
SNARC=$(realpath "${SNARC:-build/release/bin/snarc}")
scenario=${1:-builtin:paper_scara}
duration=${2:-20}
steps=${3:-2e-5 5e-5 1e-4 2e-4 5e-4 1e-3}
ref=${4:-1e-5}
joints=${JOINTS:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/nobin"
window=$(echo "$duration / 2" | bc -l)
common=(--set timing.duration="$duration" --set timing.final_window="$window")
smooth=(--set plant.pwm_bits=0)
for ((j = 0; j < joints; ++j)); do smooth+=(--set "plant.joints[$j].encoder.counts_per_rev=1099511627776"); done

# run TAG H FIDELITY...: compare into $work/TAG, CPU seconds into $work/TAG.cpu
run() {
  local tag=$1 h=$2
  shift 2
  local integ=(--set timing.integrator=rk4 --set timing.plant_step="$h")
  if [[ $h == dopri5:* ]]; then
    IFS=: read -r _ tol hmax <<< "$h"
    integ=(--set timing.integrator=dopri5 --set timing.tolerance="$tol" --set timing.plant_step="${hmax:-1e-3}")
  fi
  PATH="$work/nobin" /usr/bin/time -f "%U %S" -o "$work/$tag.time" "$SNARC" compare "$scenario" "${common[@]}" "$@" \
    "${integ[@]}" --series none -o "$work/$tag" > /dev/null 2> "$work/$tag.err" ||
    { echo "integration-accuracy: $tag failed:" >&2; cat "$work/$tag.err" >&2; exit 1; }
  awk '{print $1 + $2}' "$work/$tag.time" > "$work/$tag.cpu"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "scenario $scenario, ${duration} s, reference plant_step $ref"
for fid in smooth shipped; do
  if [ "$fid" = smooth ]; then extra=("${smooth[@]}"); else extra=(); fi
  run "${fid}_ref" "$ref" "${extra[@]}"
  for h in $steps; do run "${fid}_$h" "$h" "${extra[@]}"; done
done

/usr/bin/python3 - "$work" "$ref" $steps <<'PY'
import json, sys
work, ref, steps = sys.argv[1], sys.argv[2], sys.argv[3:]

def flat(path):
    d = json.load(open(path))
    out = {}
    def walk(prefix, v):
        if isinstance(v, bool) or v is None or isinstance(v, str):
            return
        if isinstance(v, (int, float)):
            out[prefix] = float(v)
        elif isinstance(v, dict):
            for k, w in v.items():
                walk(f"{prefix}.{k}" if prefix else k, w)
        elif isinstance(v, list):
            for i, w in enumerate(v):
                walk(f"{prefix}[{i}]", w)
    for c in d["controllers"]:
        for k in ("joints", "task"):
            if k in c:
                walk(f"{c['name']}.{k}", c[k])
    return out

for fid in ("smooth", "shipped"):
    base = flat(f"{work}/{fid}_ref/indices.json")
    cpu_ref = float(open(f"{work}/{fid}_ref.cpu").read())
    print(f"\n### {fid}\n")
    print("| plant_step | worst relative index difference | where | indices over 0.1 % | CPU s |")
    print("|---:|---:|---|---:|---:|")
    print(f"| {ref} (reference) | 0 | | 0 | {cpu_ref:.2f} |")
    for h in steps:
        cur = flat(f"{work}/{fid}_{h}/indices.json")
        worst, where, over = 0.0, "", 0
        for k, b in base.items():
            a = cur.get(k)
            if a is None:
                continue
            # counts and fractions: absolute; others relative to the reference value
            d = abs(a - b) / abs(b) if abs(b) > 1e-12 else abs(a - b)
            if d > 1e-3:
                over += 1
            if d > worst:
                worst, where = d, k
        cpu = float(open(f"{work}/{fid}_{h}.cpu").read())
        print(f"| {h} | {worst:.3g} | {where} | {over} of {len(base)} | {cpu:.2f} |")
PY
