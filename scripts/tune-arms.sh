#!/usr/bin/env bash
# Benchmark of `snarc tune --model` on the bundled 6- and 7-DOF arms (not in CI;
# docs/performance.md "Tuner" shows its output).
#
#   scripts/tune-arms.sh [OUT_DIR]        (default out/tune-arms)
#
# Environment: SNARC (binary, default build/release/bin/snarc), MODELS (default
# "models/ur5e.xml models/panda7.xml"), TIME (search budget per arm, s, default 420), EVALS
# (default 400), THREADS (default 2), DRAWS (default 2), HOLDOUT (default 4), EXTRA (more
# snarc tune options, e.g. "--global mlsl", default none).
#
# Each arm: the scenario `compare --model` builds (eq29 sized from the model: 3 periods of the
# joint sinusoid, e_f over the last one; its tune: section sets objective worst_e_f), tuned with
# the default parameter space (per-joint families tied on 3+ joints, docs/tuning.md).
# The draws: initial joint error +-0.02 rad and fresh noise seeds (a MuJoCo plant takes no
# mass spread from uncertainty:). The goal (issue 12): worst-joint e_f on the held-out draws
# improved >= 5x over the start, with the certificate holding and zero clamps.
set -euo pipefail
cd "$(dirname "$0")/.."
SNARC=${SNARC:-build/release/bin/snarc}
OUT=${1:-out/tune-arms}
MODELS=${MODELS:-models/ur5e.xml models/panda7.xml}
TIME=${TIME:-420}
EVALS=${EVALS:-400}
THREADS=${THREADS:-2}
DRAWS=${DRAWS:-2}
HOLDOUT=${HOLDOUT:-4}
EXTRA=${EXTRA:-}
[ -x "$SNARC" ] || { echo "tune-arms: $SNARC not found; build it: cmake --build build/release --target snarc" >&2; exit 2; }
mkdir -p "$OUT"
for m in $MODELS; do
  a=$(basename "$m" .xml)
  echo "tune-arms: $a (up to $TIME s, $EVALS evaluations)" >&2
  # A failed arm (e.g. a start that diverges) is reported, not fatal for the others.
  "$SNARC" tune --model "$m" --set uncertainty.initial_q=0.02 --time "$TIME" --evals "$EVALS" --draws "$DRAWS" \
    --holdout "$HOLDOUT" --threads "$THREADS" $EXTRA -o "$OUT/$a" > "$OUT/$a.log" 2>&1 || echo "tune-arms: $a: exit $?" >&2
done

/usr/bin/python3 - "$OUT" $MODELS <<'PY'
import json, os, sys
out, models = sys.argv[1], sys.argv[2:]
print("## snarc tune --model benchmark (scripts/tune-arms.sh)\n")
print("| arm | joints | evaluations (rejected) | wall s / CPU s | worst-joint e_f start -> tuned, held-out mean (mrad) | improvement | worst held-out draw (mrad) | certified | clamps | goal (>= 5x) |")
print("| --- | ---: | ---: | --- | --- | ---: | ---: | --- | ---: | --- |")
for m in models:
    a = os.path.basename(m)[:-4]
    f = f"{out}/{a}/tune.json"
    if not os.path.exists(f):
        print(f"| {a} | | | | no result (see {out}/{a}.log) | | | | | NOT MET |")
        continue
    t = json.load(open(f))
    ef = lambda st: [j["e_f"]["mean"] * 1e3 for j in st["joints"]]
    s, u = ef(t["start_holdout"]), ef(t["tuned_holdout"])
    w = max(j["e_f"]["worst"] for j in t["tuned_holdout"]["joints"]) * 1e3
    imp = max(s) / max(u) if max(u) > 0 else float("inf")
    cert = t["tuned_nominal"].get("certified", False)
    cl = t["tuned_nominal"].get("clamp_count", 0) + t["tuned_holdout"].get("clamped", 0)
    ok = imp >= 5 and cert and cl == 0
    print(f"| {a} | {len(s)} | {t['evaluations']} ({t['rejected']}) | {t['wall_s']:.0f} / {t['cpu_s']:.0f} | "
          f"{max(s):.3g} -> {max(u):.3g} | {imp:.2f}x | {w:.3g} | {'yes' if cert else 'no'} | {cl} | {'MET' if ok else 'NOT MET'} |")
    print(f"|  | per joint | | | {' / '.join(f'{x:.3g}' for x in s)} -> {' / '.join(f'{x:.3g}' for x in u)} | | | | | |")
PY
