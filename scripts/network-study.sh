#!/usr/bin/env bash
# One-factor-at-a-time study of the eq29 controller's network and projection design on the
# built-in paper scenario (docs/tuning.md shows and explains the output).
#
#   scripts/network-study.sh [SNARC] [KEEP_DIR]
#
# SNARC     the snarc binary (default: build/release/bin/snarc of this repository)
# KEEP_DIR  optional: keep each run's output folder (indices.json, series CSV, ...) here;
#           by default they go to a temporary folder that is removed at the end.
#
# Every variant runs `snarc run builtin:paper_scara --controller eq29` with --set overrides.
# Whenever the network or the weight set changes, the weight bound w_bar is re-budgeted so
# that the certificate  M + w_bar * sup||sigma|| + alpha_bar  stays at LIMIT - MARGIN
# (23.8 V, the shipped design's total): two 2-second probe runs with w_bar = 1 and 2
# (allow_uncertified) give the certified bound b(w_bar) = M + alpha_bar + w_bar * S, so
# S = b(2) - b(1) (sup ||sigma||_1 for the box, sup ||sigma||_2 for the balls) and
# w_bar = (LIMIT - MARGIN - (b(1) - S)) / S, rounded down to 3 significant digits.
# The output is Markdown on stdout (one table per factor); progress goes to stderr.
# Needs only bash and /usr/bin/python3 (standard library).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SNARC="${1:-$here/build/release/bin/snarc}"
KEEP="${2:-}"
PY=/usr/bin/python3
SCEN=builtin:paper_scara
C='controllers[eq29]'
LIMIT=24      # motor.u_max of the scenario, V
MARGIN=0.2    # V below the limit, as in the shipped design (bound 23.80 V)

[[ -x "$SNARC" ]] || { echo "network-study: snarc binary not found: $SNARC (build it or pass its path)" >&2; exit 1; }
[[ -x "$PY" ]] || { echo "network-study: $PY not found" >&2; exit 1; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/network-study.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
if [[ -n "$KEEP" ]]; then mkdir -p "$KEEP"; out="$(cd "$KEEP" && pwd)"; else out="$tmp/runs"; mkdir -p "$out"; fi
mkdir -p "$tmp/nogp"   # an empty PATH: snarc skips the gnuplot figures (not needed here)
n=0

# snarc run with an empty PATH (no figures); keeps stdout/stderr in the run folder.
snarc_run() {  # dir args...
  local dir="$1"; shift
  local rc=0
  env PATH="$tmp/nogp" "$SNARC" run "$SCEN" --controller eq29 -o "$dir" "$@" >"$dir.stdout" 2>"$dir.stderr" || rc=$?
  if [[ $rc -ne 0 && $rc -ne 3 ]]; then
    echo "network-study: snarc failed (exit $rc) for: $*" >&2
    cat "$dir.stderr" >&2
    return 1
  fi
}

# Prints the re-budgeted w_bar for the given overrides (network / projection).
budget() {  # args...
  local p1="$tmp/probe1" p2="$tmp/probe2"
  local probe=(--set timing.duration=2 --set timing.final_window=1 --set "$C.allow_uncertified=true")
  snarc_run "$p1" "$@" "${probe[@]}" --set "$C.projection.w_bar=1"
  snarc_run "$p2" "$@" "${probe[@]}" --set "$C.projection.w_bar=2"
  "$PY" - "$p1/indices.json" "$p2/indices.json" "$LIMIT" "$MARGIN" <<'EOF'
import json, math, sys
b1 = json.load(open(sys.argv[1]))["controllers"][0]["certified_bound"]
b2 = json.load(open(sys.argv[2]))["controllers"][0]["certified_bound"]
limit, margin = float(sys.argv[3]), float(sys.argv[4])
w = math.inf
for x1, x2 in zip(b1, b2):
    s = x2 - x1                      # sup ||sigma|| (the norm the set's bound uses)
    rest = x1 - s                    # M + alpha_bar
    w = min(w, (limit - margin - rest) / s)
if not (w > 0 and math.isfinite(w)):
    sys.exit("network-study: no positive w_bar fits the budget")
e = math.floor(math.log10(w)) - 2    # round down to 3 significant digits
print(f"{math.floor(w / 10**e) * 10**e:.{max(0, -e)}f}")
EOF
}

# One variant: label, then "budget" or "keep" (w_bar as shipped/given), then overrides.
row() {  # label mode args...
  local label="$1" mode="$2"; shift 2
  n=$((n + 1))
  local dir="$out/run$(printf %02d $n)"
  local extra=()
  local wb="-"
  if [[ "$mode" == budget ]]; then
    wb="$(budget "$@")"
    extra=(--set "$C.projection.w_bar=$wb")
  fi
  echo "network-study: [$n] $label (w_bar $wb)" >&2
  snarc_run "$dir" "$@" "${extra[@]}"
  printf '%s\n' "$*" >"$dir.args"
  if [[ -n "${DIAG:-}" ]]; then
    "$PY" -c 'import json,sys; c=json.load(open(sys.argv[1]))["controllers"][0]; print(sys.argv[2], sys.argv[3], c["joints"][0]["e_f"], sep="|")' \
      "$dir/indices.json" "$label|$DIAG" "$wb" >>"$tmp/diag.txt"
  fi
  "$PY" - "$dir/indices.json" "$label" "$wb" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))["controllers"][0]
label, wb = sys.argv[2], sys.argv[3]
j = c["joints"]
f = lambda x: "n/a" if x is None else f"{1000 * x:.3g}"
bound = f"{max(c['certified_bound']):.2f}" if c["certified_bound"] else "-"
ok = "yes" if c["certified"] else "**no**"
done = "" if c["completed"] else " (diverged)"
print(f"| {label} | {wb} | {bound} | {f(j[0]['e_f'])} | {f(j[1]['e_f'])} | "
      f"{f(j[0]['rms_e'])} | {f(j[1]['rms_e'])} | {j[0]['u_peak']:.1f} / {j[1]['u_peak']:.1f} | {ok}{done} |")
EOF
}

header() {  # title
  printf '\n### %s\n\n' "$1"
  echo "| variant | w̄ | bound (V) | e_f j1 (mrad) | e_f j2 (mrad) | rms(e) j1 (mrad) | rms(e) j2 (mrad) | u_peak j1 / j2 (V) | certified |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
}

NET="$C.network"
echo "## Network study: eq29 on builtin:paper_scara (one factor at a time)"
echo
echo "Shipped design: ℓ = 32, arc_length centres, width 0.7, auto scaling, Γ_W = 200, box set,"
echo "60 s run, e_f over the final 6.283 s. w̄ re-budgeted for each network so that the"
echo "certified bound is ≤ $LIMIT − $MARGIN V (\"-\": w̄ as shipped). Generated by scripts/network-study.sh."

header "1. Input scaling"
row "auto: each input onto [-1, 1] (shipped)" budget
row "none: raw inputs (gain 1, offset 0), width 0.7" budget --set "$NET.scaling={gain: [1,1,1,1,1,1], offset: [0,0,0,0,0,0]}"

header "2. Centre placement (ℓ = 32 unless said)"
DIAG="arc_length|32|0.7" row "arc_length (shipped)" budget
DIAG="trajectory|32|0.7" row "trajectory (equal time)" budget --set "$NET.placement=trajectory"
row "grid 2^6 (ℓ = 64), width 0.7" budget --set "$NET.placement=grid" --set "$NET.count=64" --set "$NET.grid=[2,2,2,2,2,2]"
row "grid 2^6 (ℓ = 64), width 1.4" budget --set "$NET.placement=grid" --set "$NET.count=64" --set "$NET.grid=[2,2,2,2,2,2]" --set "$NET.width=1.4"
DIAG="arc_length|64|0.35" row "arc_length, ℓ = 64, width 0.35 (same ℓ as the grid)" budget --set "$NET.count=64" --set "$NET.width=0.35"

header "3. Width (ℓ = 32, arc_length)"
for w in 0.3 0.5 0.7 1.0 1.5; do
  tag=""; [[ $w == 0.7 ]] && tag=" (shipped)"
  DIAG="arc_length|32|$w" row "width $w$tag" budget --set "$NET.width=$w"
done

header "4a. Number of centres ℓ, width ∝ 1/ℓ (0.7 · 32/ℓ, constant overlap along the path)"
for l in 8 16 32 64 128; do
  w=$("$PY" -c "print(f'{0.7 * 32 / $l:g}')")
  tag=""; [[ $l == 32 ]] && tag=" (shipped)"
  DIAG="arc_length|$l|$w" row "ℓ = $l, width $w$tag" budget --set "$NET.count=$l" --set "$NET.width=$w"
done

header "4b. Number of centres ℓ, width fixed at 0.7"
for l in 8 16 32 64 128; do
  tag=""; [[ $l == 32 ]] && tag=" (shipped)"
  DIAG="arc_length|$l|0.7" row "ℓ = $l, width 0.7$tag" budget --set "$NET.count=$l"
done

header "5. Learning rate Γ_W"
for g in 0 20 50 200 1000; do
  tag=""; [[ $g == 200 ]] && tag=" (shipped)"; [[ $g == 0 ]] && tag=" (= eq29_no_network)"
  row "Γ_W = $g$tag" keep --set "$C.Gamma_W=$g"
done

header "6. Run length (e_f over the final 6.283 s)"
for d in 20 40 60 120; do
  tag=""; [[ $d == 60 ]] && tag=" (shipped)"
  row "$d s$tag" keep --set "timing.duration=$d"
done

header "7. Weight set at the same certificate"
row "box \\|W_ik\\| ≤ w̄ (bound w̄ · sup‖σ‖₁, shipped)" budget
row "row ball ‖W_i‖₂ ≤ w̄ (bound w̄ · sup‖σ‖₂)" budget --set "$C.projection.kind=row_ball"
row "Frobenius ‖W‖_F ≤ w̄ (bound w̄ · sup‖σ‖₂)" budget --set "$C.projection.kind=frobenius"
DIAG="arc_length|32|0.7" row "box, w̄ = 7 (uncertified, for reference)" keep --set "$C.projection.w_bar=7" --set "$C.allow_uncertified=true"

# 8. Why: what the box set lets the network deliver where joint 1 needs the most voltage.
# The box certificate charges w_bar * sup_t ||sigma(x_d(t))||_1 (snarc's sup adds a Lipschitz
# allowance for the 1 ms sampling), but at time t the network output is at most
# w_bar * ||sigma(x_d(t))||_1. This section rebuilds the design in Python (same path, inverse
# kinematics, auto scaling, centre placement and Gaussians; derivatives by finite differences)
# and evaluates ||sigma||_1 at the joint-1 speed peak t* (where the back-EMF demand of
# ~14 V peaks). It needs no snarc run.
echo
echo "### 8. Network capacity at the joint-1 demand peak (box set; reconstruction in Python)"
echo
echo "cap(t*) = w̄ · ‖σ(x_d(t*))‖₁ is the most the network can add at the speed peak of joint 1;"
echo "sampled sup is max_t ‖σ‖₁ on a 1 ms grid, certified sup is what snarc charges (sampled sup + Lipschitz allowance)."
echo
"$PY" - "$tmp/diag.txt" <<'EOF'
import math, sys
l1, l2, cx, cy, a, om = 0.5, 0.45, 0.63, 0.0, 0.25, 1.0   # scenarios/paper_scara.yaml
def q(t):                                                # elbow down: q2 >= 0
    x, y = cx + a * math.sin(om * t), cy + a * math.sin(2 * om * t)
    q2 = math.acos(max(-1.0, min(1.0, (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2))))
    return (math.atan2(y, x) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2)), q2)
def xd(t, h=1e-4):
    m, c, p = q(t - h), q(t), q(t + h)
    return [c[0], c[1], (p[0] - m[0]) / (2 * h), (p[1] - m[1]) / (2 * h),
            (p[0] - 2 * c[0] + m[0]) / h / h, (p[1] - 2 * c[1] + m[1]) / h / h]
T = 2 * math.pi / om
NS = 6283                                                # 1 ms grid, as snarc
X = [xd(T * k / NS) for k in range(NS + 1)]
lo = [min(x[j] for x in X) for j in range(6)]
hi = [max(x[j] for x in X) for j in range(6)]
sc = lambda x: [(x[j] - 0.5 * (hi[j] + lo[j])) / (0.5 * (hi[j] - lo[j])) for j in range(6)]
Y = [sc(x) for x in X]
def arc(n, samples=20000):                               # as RbfNetwork::place_by_arc_length
    P = [sc(xd(T * k / samples)) for k in range(samples + 1)]
    d = [math.dist(P[k], P[k + 1]) for k in range(samples)]
    step, C, w = sum(d) / n, [], 0.0
    for k in range(samples):
        while len(C) < n and w + d[k] >= step * len(C):
            f = (step * len(C) - w) / d[k] if d[k] > 0 else 0.0
            C.append([P[k][j] + f * (P[k + 1][j] - P[k][j]) for j in range(6)])
        w += d[k]
    return C
kpk = max(range(NS), key=lambda k: abs(X[k][2]))         # peak |qd_d1|
print(f"t* = {T * kpk / NS:.3f} s in each period (|q̇_d1| = {abs(X[kpk][2]):.2f} rad/s)")
print()
print("| variant | placement, ℓ, width | w̄ | sampled sup‖σ‖₁ | certified sup‖σ‖₁ | ‖σ(t*)‖₁ | cap(t*) (V) | e_f j1 (mrad) |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
cache, seen = {}, set()
for line in open(sys.argv[1], encoding="utf-8"):
    label, place, n, width, wb, ef = line.rstrip("\n").split("|")
    n, width = int(n), float(width)
    key = (place, n, width)
    if (key, wb) in seen:                                # the shipped design appears in several groups
        continue
    seen.add((key, wb))
    if key not in cache:
        C = arc(n) if place == "arc_length" else [sc(xd(T * k / n)) for k in range(n)]
        s = [sum(math.exp(-math.dist(y, c) ** 2 / width ** 2) for c in C) for y in Y]
        cache[key] = (max(s), s[kpk])
    sup, at = cache[key]
    if wb == "-":
        wb, cert = "7", "–"                              # the uncertified reference row
    else:
        cert = f"≈{(24 - 0.2 - 7.5) / float(wb):.3g}"   # from w_bar = (LIMIT - MARGIN - M - alpha_bar) / sup
    print(f"| {label} | {place}, {n}, {width:g} | {wb} | {sup:.3g} | {cert} | {at:.3g} | {float(wb) * at:.1f} | {1000 * float(ef):.3g} |")
EOF
echo "network-study: $n runs done" >&2
