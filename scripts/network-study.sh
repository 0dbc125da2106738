#!/usr/bin/env bash
# One-factor-at-a-time study of the eq29 controller's network and projection design on the
# built-in paper scenario (docs/network-study.md shows and explains the output).
#
#   scripts/network-study.sh [SNARC] [KEEP_DIR]
#
# SNARC     the snarc binary (default: build/release/bin/snarc of this repository)
# KEEP_DIR  optional: keep each run's output folder (indices.json, series CSV, ...) here;
#           by default they go to a temporary folder that is removed at the end.
#
# The centre of every one-factor variation is the shipped design, read once from
# `snarc show builtin:paper_scara` (the scenario embedded in that binary, i.e.
# scenarios/paper_scara.yaml at build time): centre count, width, placement, Gamma_W, w_bar,
# M, alpha_bar, run length, final window, u_max and the path. The variations are multiples
# of those values; nothing in this script assumes a particular shipped width or w_bar. The
# only other design numbers here are PREV_WIDTH (the width of the design shipped before the
# current one, shown for comparison; its w_bar is re-derived with the former 1 ms sup
# estimate) and UNCERT_FACTOR (the uncertified references: w_bar x this factor).
#
# Every variant runs `snarc run builtin:paper_scara --controller eq29` with --set overrides.
# Whenever the network or the weight set changes, the weight bound w_bar is re-budgeted so
# that the certificate  M + w_bar * sup||sigma|| + alpha_bar  stays at or below B, the
# certified bound of the shipped design (read from a run of it; it must be <= u_max): two
# 2-second probe runs with w_bar = 1 and 2 (allow_uncertified) give the certified bound
# b(w_bar) = M + alpha_bar + w_bar * S, so S = b(2) - b(1) (snarc's certified
# sup ||sigma||_1 for the box, sup ||sigma||_2 for the balls) and
# w_bar = (B - (b(1) - S)) / S, rounded down to 3 significant digits. Rows that keep the
# shipped network and weight set use the shipped w_bar as it is.
# The output is Markdown on stdout (one table per factor); progress goes to stderr.
# Needs only bash and /usr/bin/python3 (standard library).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SNARC="${1:-$here/build/release/bin/snarc}"
KEEP="${2:-}"
PY=/usr/bin/python3
SCEN=builtin:paper_scara
C='controllers[eq29]'
PREV_WIDTH=0.7      # width of the design shipped before the current one (docs/network-study.md, history)
UNCERT_FACTOR=1.35  # uncertified references (tables 3b, 7): w_bar x this factor

[[ -x "$SNARC" ]] || { echo "network-study: snarc binary not found: $SNARC (build it or pass its path)" >&2; exit 1; }
[[ -x "$PY" ]] || { echo "network-study: $PY not found" >&2; exit 1; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/network-study.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
if [[ -n "$KEEP" ]]; then mkdir -p "$KEEP"; out="$(cd "$KEEP" && pwd)"; else out="$tmp/runs"; mkdir -p "$out"; fi
mkdir -p "$tmp/nogp"   # an empty PATH: snarc skips the gnuplot figures (not needed here)
n=0

# ---- The shipped design, from the resolved scenario -------------------------------------
"$SNARC" show "$SCEN" >"$tmp/scenario.yaml"
design="$("$PY" - "$tmp/scenario.yaml" <<'EOF'
import re, shlex, sys
text = open(sys.argv[1], encoding="utf-8").read()
def fail(msg):
    sys.exit(f"network-study: cannot read the shipped design from `snarc show`: {msg}")
m = re.search(r"^  - name: eq29\n(.*?)(?=^  - name: |\Z)", text, re.S | re.M)
if not m:
    fail("no controller eq29")
ctl = m.group(1)
def one(src, key, what):
    v = re.findall(rf"^\s*{key}: (.+)$", src, re.M)
    if len(v) != 1:
        fail(f"{what}: expected one '{key}:', found {len(v)}")
    return v[0].strip()
def same(vals, what):                     # per-joint values: the study needs them equal
    vals = [v.strip() for v in vals]
    if not vals or any(v != vals[0] for v in vals):
        fail(f"{what} differs between joints ({vals}); the study uses one value for all")
    return vals[0]
lst = lambda s: [x for x in s.strip("[]").split(",")]
def section(name):
    s = re.search(rf"^{name}:\n((?:  .*\n)+)", text, re.M)
    if not s:
        fail(f"no section {name}")
    return s.group(1)
timing, traj = section("timing"), section("trajectory")
net = re.search(r"^    network:\n((?:      .*\n)+)", ctl, re.M).group(1)
proj = re.search(r"^    projection:\n((?:      .*\n)+)", ctl, re.M).group(1)
arm = one(text, "arm", "plant.arm")
armv = dict(re.findall(r"(\w+): ([-0-9.e+]+)", arm))
if one(traj, "kind", "trajectory") != "infinity" or float(one(traj, "t_ramp", "trajectory")) != 0:
    fail("section 8 reconstructs only the infinity path without ramp")
if one(net, "scaling", "network") != "auto":
    fail("the shipped network is expected to use auto scaling")
v = {
    "SHIP_COUNT": one(net, "count", "network"),
    "SHIP_PLACEMENT": one(net, "placement", "network"),
    "SHIP_WIDTH": one(net, "width", "network"),
    "SHIP_KIND": one(proj, "kind", "projection"),
    "SHIP_WBAR": same(lst(one(proj, "w_bar", "projection")), "w_bar"),
    "SHIP_ALPHA": one(proj, "alpha_bar", "projection"),
    "SHIP_GAMMA": same(lst(one(ctl, "Gamma_W", "eq29")), "Gamma_W"),
    "SHIP_K1": same(lst(one(ctl, "K1", "eq29")), "K1"),
    "SHIP_LAMBDA": same(lst(one(ctl, "Lambda", "eq29")), "Lambda"),
    "SHIP_M": same(re.findall(r"\bM: ([-0-9.e+]+)", one(ctl, "control_sat", "eq29")), "control_sat.M"),
    "DURATION": one(timing, "duration", "timing"),
    "WINDOW": one(timing, "final_window", "timing"),
    "U_MAX": same(re.findall(r"u_max: ([-0-9.e+]+)", text), "motor.u_max"),
    "ELBOW": one(traj, "elbow", "trajectory"),
    "GEOM": " ".join([armv["l1"], armv["l2"]] + [one(traj, k, "trajectory") for k in ("cx", "cy", "a", "omega")]),
}
for k, x in v.items():
    print(f"{k}={shlex.quote(x)}")
EOF
)"
eval "$design"
[[ "$SHIP_PLACEMENT" == arc_length && "$SHIP_KIND" == box ]] || {
  echo "network-study: the tables assume an arc_length / box shipped design (found $SHIP_PLACEMENT / $SHIP_KIND)" >&2; exit 1; }

# x * factor, printed compactly (0.3, not 0.30000000000000004).
mul() { "$PY" -c "import sys; print(f'{round(float(sys.argv[1]) * float(sys.argv[2]), 6):g}')" "$1" "$2"; }
# Rounded down to 3 significant digits.
floor3() { "$PY" -c "
import math, sys
w = float(sys.argv[1]); e = math.floor(math.log10(w)) - 2
print(f'{math.floor(w / 10**e + 1e-9) * 10**e:.{max(0, -e)}f}')" "$1"; }

# snarc run with an empty PATH (no figures); keeps stdout/stderr in the run folder.
# eq29_no_network (base: eq29, 22.4 V feedback) inherits each variant's network and weight set:
# with a wide network its certificate exceeds u_max, and the balls take one w_bar, not its
# per-joint list. The study runs eq29 only: that check is waived and its w_bar given as one number.
snarc_run() {  # dir controller args...
  local dir="$1" ctl="$2"; shift 2
  local rc=0
  env PATH="$tmp/nogp" "$SNARC" run "$SCEN" --controller "$ctl" -o "$dir" --series-format csv --series-precision exact \
    --set "controllers[eq29_no_network].allow_uncertified=true" --set "controllers[eq29_no_network].projection.w_bar=0.01" "$@" >"$dir.stdout" 2>"$dir.stderr" || rc=$?
  if [[ $rc -ne 0 && $rc -ne 3 ]]; then
    echo "network-study: snarc failed (exit $rc) for: $*" >&2
    cat "$dir.stderr" >&2
    return 1
  fi
}

# The certified bound B of the shipped design: the budget every re-budgeted variant keeps.
snarc_run "$tmp/shipped" eq29
B="$("$PY" -c 'import json,sys; print(repr(max(json.load(open(sys.argv[1]))["controllers"][0]["certified_bound"])))' "$tmp/shipped/indices.json")"
"$PY" -c 'import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) else 1)' "$B" "$U_MAX" || {
  echo "network-study: the shipped design's bound $B V is above u_max $U_MAX V" >&2; exit 1; }
B2="$("$PY" -c "print(f'{float(\"$B\"):.2f}')")"

# Section 8 and table 3b rebuild the network design in Python (same path, inverse kinematics,
# auto scaling, centre placement and Gaussians; derivatives by finite differences) to evaluate
# ||sigma(x_d(t))||_1 along the path and sup ||sigma||_1 as snarc estimates it now (T/20000
# grid) and did before (1 ms grid), both with snarc's Lipschitz allowance.
export R_B="$B" R_REST="$("$PY" -c "print($SHIP_M + $SHIP_ALPHA)")" R_GEOM="$GEOM" R_ELBOW="$ELBOW"
cat >"$tmp/recon.py" <<'EOF'
import math, os, sys
E = os.environ
B, rest = float(E["R_B"]), float(E["R_REST"])
l1, l2, cx, cy, a, om = map(float, E["R_GEOM"].split())
sgn = 1.0 if E["R_ELBOW"] == "down" else -1.0
def q(t):                                                # elbow down: q2 >= 0
    x, y = cx + a * math.sin(om * t), cy + a * math.sin(2 * om * t)
    q2 = sgn * math.acos(max(-1.0, min(1.0, (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2))))
    return (math.atan2(y, x) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2)), q2)
def xd(t, h=1e-4):
    m, c, p = q(t - h), q(t), q(t + h)
    return [c[0], c[1], (p[0] - m[0]) / (2 * h), (p[1] - m[1]) / (2 * h),
            (p[0] - 2 * c[0] + m[0]) / h / h, (p[1] - 2 * c[1] + m[1]) / h / h]
T = 2 * math.pi / om
N1 = max(1000, int(T / 1e-3))                            # snarc's range grid (~1 ms)
R = [xd(T * k / N1) for k in range(N1 + 1)]
lo = [min(x[j] for x in R) for j in range(6)]
hi = [max(x[j] for x in R) for j in range(6)]
sc = lambda x: [(x[j] - 0.5 * (hi[j] + lo[j])) / (0.5 * (hi[j] - lo[j])) for j in range(6)]
def grid(dt):                                            # scaled x_d on t = 0, dt, ... <= T
    return [sc(xd(k * dt)) for k in range(int(T / dt + 1e-9) + 1)]
Yf, Yo = grid(T / 20000), grid(1e-3)                     # snarc now / snarc before (1 ms)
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
def sup1(C, width, Y):                                   # sampled and certified sup ||sigma||_1
    s = max(sum(math.exp(-math.dist(y, c) ** 2 / width ** 2) for c in C) for y in Y)
    step = max(math.dist(Y[k], Y[k + 1]) for k in range(len(Y) - 1))
    return s, min(s + len(C) * 0.8577638849607068 / width * step / 2, len(C))
ts = [T * k / 20000 for k in range(20001)]
kpk = max(range(len(ts)), key=lambda k: abs(xd(ts[k])[2]))   # peak |qd_d1|
tstar = ts[kpk]
def e1_peaks(d):                                         # final window of the run's series
    best, tb, away = 0.0, 0.0, 0.0
    with open(f"{d}/series_eq29.csv") as fh:
        head = fh.readline().split(",")
        ti, ei = head.index("t[s]"), head.index("e_1[rad]")
        for line in fh:
            r = line.split(",")
            t = float(r[ti])
            if t < dur - win - 1e-9:
                continue
            e = abs(float(r[ei]))
            if e > best:
                best, tb = e, t % T
            dt = abs((t % T) - tstar)
            if min(dt, T - dt) > 0.5:
                away = max(away, e)
    return best, tb, away
def net(place, n, width):
    return arc(n) if place == "arc_length" else [sc(xd(T * k / n)) for k in range(n)]
if sys.argv[1] == "oldw":                                # w_bar the 1 ms estimate allowed within B
    _, old = sup1(net(sys.argv[2], int(sys.argv[3]), float(sys.argv[4])), float(sys.argv[4]), Yo)
    w = (B - rest) / old
    e = math.floor(math.log10(w)) - 2
    print(f"{math.floor(w / 10**e) * 10**e:.{max(0, -e)}f}")
    sys.exit(0)
diag, demand, k1, lam, dur, win = sys.argv[2:8]
demand, k1lam, dur, win = float(demand), float(k1) * float(lam), float(dur), float(win)
print(f"t* = {tstar:.3f} s in each period (|q̇_d1| = {abs(xd(tstar)[2]):.2f} rad/s); "
      f"joint-1 demand peak {demand:.1f} V (table 0); B = {B:.2f} V, M + ᾱ = {rest:g} V")
print()
print("| variant | placement, ℓ, width | w̄ | sup‖σ‖₁ sampled | certified | snarc | 1 ms (before) | ‖σ(t*)‖₁ | cap(t*) (V) | shortfall (V) | shortfall/(K1·Λ) (mrad) | e_f j1 (mrad) | max\\|e₁\\| at t mod T (s) | max\\|e₁\\| away from t* (mrad) |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
cache = {}
for line in open(diag, encoding="utf-8"):
    label, place, n, width, wb, S, d = line.rstrip("\n").split("|")
    n, width, wb = int(n), float(width), float(wb)
    key = (place, n, width)
    if key not in cache:
        C = net(place, n, width)
        s, cert = sup1(C, width, Yf)
        _, old = sup1(C, width, Yo)
        at = sum(math.exp(-math.dist(sc(xd(tstar)), c) ** 2 / width ** 2) for c in C)
        cache[key] = (s, cert, old, at)
    s, cert, old, at = cache[key]
    cap = wb * at
    short = max(0.0, demand - cap)
    ef, tb, away = e1_peaks(d)
    print(f"| {label} | {place}, {n}, {width:g} | {wb:g} | {s:.3g} | {cert:.3g} | {float(S):.3g} | {old:.3g} | "
          f"{at:.3g} | {cap:.1f} | {short:.1f} | {1000 * short / k1lam:.2g} | {1000 * ef:.3g} | {tb:.2f} | {1000 * away:.3g} |")
EOF

# Prints "w_bar S" for the given overrides (network / projection): the re-budgeted w_bar and
# snarc's certified sup ||sigma|| (of the joint that binds).
budget() {  # args...
  local p1="$tmp/probe1" p2="$tmp/probe2"
  local probe=(--set timing.duration=2 --set timing.final_window=1 --set "$C.allow_uncertified=true")
  snarc_run "$p1" eq29 "$@" "${probe[@]}" --set "$C.projection.w_bar=1"
  snarc_run "$p2" eq29 "$@" "${probe[@]}" --set "$C.projection.w_bar=2"
  "$PY" - "$p1/indices.json" "$p2/indices.json" "$B" <<'EOF'
import json, math, sys
b1 = json.load(open(sys.argv[1]))["controllers"][0]["certified_bound"]
b2 = json.load(open(sys.argv[2]))["controllers"][0]["certified_bound"]
target = float(sys.argv[3])
w, S = math.inf, 0.0
for x1, x2 in zip(b1, b2):
    s = x2 - x1                      # sup ||sigma|| (the norm the set's bound uses)
    rest = x1 - s                    # M + alpha_bar
    if (target - rest) / s < w:
        w, S = (target - rest) / s, s
if not (w > 0 and math.isfinite(w)):
    sys.exit("network-study: no positive w_bar fits the budget")
e = math.floor(math.log10(w)) - 2    # round down to 3 significant digits
print(f"{math.floor(w / 10**e) * 10**e:.{max(0, -e)}f} {S!r}")
EOF
}

# One variant: label, mode, then overrides. mode: "budget" (re-budget w_bar), "keep" (w_bar as
# shipped) or "wbar=X" (w_bar = X as given, no re-budget). With DIAG="placement|count|width"
# the row also goes to section 8 (the probe runs then give snarc's certified sup).
row() {  # label mode args...
  local label="$1" mode="$2"; shift 2
  n=$((n + 1))
  local dir="$out/run$(printf %02d $n)"
  local extra=() wb="$SHIP_WBAR" S="" r
  if [[ "$mode" == budget || -n "${DIAG:-}" ]]; then
    r="$(budget "$@")"; S="${r#* }"
    [[ "$mode" == budget ]] && wb="${r% *}"
  fi
  [[ "$mode" == wbar=* ]] && wb="${mode#wbar=}"
  [[ "$mode" != keep ]] && extra=(--set "$C.projection.w_bar=$wb")
  echo "network-study: [$n] $label (w_bar $wb)" >&2
  snarc_run "$dir" eq29 "$@" "${extra[@]}"
  printf '%s\n' "$*" >"$dir.args"
  if [[ -n "${DIAG:-}" ]]; then
    printf '%s|%s|%s|%s|%s\n' "$label" "$DIAG" "$wb" "$S" "$dir" >>"$tmp/diag.txt"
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
task = c.get("task", {}).get("final_max_mm")
task = "n/a" if task is None else f"{task:.3g}"
print(f"| {label} | {wb} | {bound} | {f(j[0]['e_f'])} | {f(j[1]['e_f'])} | {task} | "
      f"{f(j[0]['rms_e'])} | {f(j[1]['rms_e'])} | {j[0]['u_peak']:.1f} / {j[1]['u_peak']:.1f} | {ok}{done} |")
EOF
}

header() {  # title
  printf '\n### %s\n\n' "$1"
  echo "| variant | w̄ | bound (V) | e_f j1 (mrad) | e_f j2 (mrad) | task final (mm) | rms(e) j1 (mrad) | rms(e) j2 (mrad) | u_peak j1 / j2 (V) | certified |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
}

NET="$C.network"
L=$SHIP_COUNT W=$SHIP_WIDTH G=$SHIP_GAMMA
SHIP="arc_length|$L|$W"
echo "## Network study: eq29 on builtin:paper_scara (one factor at a time)"
echo
echo "Shipped design (read from \`snarc show\`): ℓ = $L, $SHIP_PLACEMENT centres, width $W, auto scaling,"
echo "Γ_W = $G, $SHIP_KIND set with w̄ = $SHIP_WBAR, M = $SHIP_M V, ᾱ = $SHIP_ALPHA V, ${DURATION} s run,"
echo "e_f over the final $WINDOW s. Its certified bound B = $B2 V (u_max = $U_MAX V) is the budget:"
echo "w̄ is re-budgeted for each other network or weight set so that the certified bound is ≤ B."
echo "\"task final\" is the largest Cartesian tip error over the final window. Generated by scripts/network-study.sh."

# ---- 0. The demand: what the ideal inverse model needs -----------------------------------
# computed_torque (exact model, true velocity) started on the path: over the final window its
# voltage is the plant's inverse-model voltage along q_d (its error there is ~0.1 mrad).
snarc_run "$tmp/ct" computed_torque --set "initial.q=[0,0]"
echo
echo "### 0. Voltage the path needs (ideal inverse model)"
echo
echo "\`computed_torque\` (exact model) started on the path; u over the final $WINDOW s."
echo
"$PY" - "$tmp/ct" "$DURATION" "$WINDOW" "$tmp/demand.txt" $GEOM <<'EOF'
import csv, json, math, sys
d, dur, win = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
T = 2 * math.pi / float(sys.argv[10])
c = json.load(open(f"{d}/indices.json"))["controllers"][0]
pk, sq, nn, tp = [0.0, 0.0], [0.0, 0.0], 0, [0.0, 0.0]
with open(f"{d}/series_computed_torque.csv", newline="") as fh:
    for r in csv.DictReader(fh):
        t = float(r["t[s]"])
        if t < dur - win - 1e-9:
            continue
        nn += 1
        for j in (0, 1):
            u = float(r[f"u_applied_{j + 1}[V]"])
            sq[j] += u * u
            if abs(u) > pk[j]:
                pk[j], tp[j] = abs(u), t % T
print("| joint | peak |u| (V) | at t mod T (s) | rms(u) (V) | e_f (mrad) |")
print("| --- | ---: | ---: | ---: | ---: |")
for j in (0, 1):
    print(f"| {j + 1} | {pk[j]:.1f} | {tp[j]:.2f} | {math.sqrt(sq[j] / nn):.1f} | {1000 * c['joints'][j]['e_f']:.2g} |")
open(sys.argv[4], "w").write(f"{pk[0]!r}\n")
EOF
DEMAND1="$(cat "$tmp/demand.txt")"

header "1. Input scaling"
row "auto: each input onto [-1, 1] (shipped)" keep
row "none: raw inputs (gain 1, offset 0), width $W" budget --set "$NET.scaling={gain: [1,1,1,1,1,1], offset: [0,0,0,0,0,0]}"

header "2. Centre placement (ℓ = $L unless said)"
DIAG="$SHIP" row "arc_length (shipped)" keep
DIAG="trajectory|$L|$W" row "trajectory (equal time)" budget --set "$NET.placement=trajectory"
for f in 1 2 3; do
  gw=$(mul "$W" $f)
  row "grid 2^6 (ℓ = 64), width $gw" budget --set "$NET.placement=grid" --set "$NET.count=64" --set "$NET.grid=[2,2,2,2,2,2]" --set "$NET.width=$gw"
done
w64=$(mul "$W" "$("$PY" -c "print($L / 64)")")
DIAG="arc_length|64|$w64" row "arc_length, ℓ = 64, width $w64 (same ℓ as the grid)" budget --set "$NET.count=64" --set "$NET.width=$w64"

header "3. Width (ℓ = $L, arc_length)"
for f in 0.6 0.8 1 1.2 1.4 2 3; do
  w=$(mul "$W" $f)
  if [[ $f == 1 ]]; then
    DIAG="$SHIP" row "width $w (shipped)" keep
  else
    tag=""; [[ $w == "$PREV_WIDTH" ]] && tag=" (previous design's width)"
    DIAG="arc_length|$L|$w" row "width $w$tag" budget --set "$NET.width=$w"
  fi
done

# 3b. What the finer sampling of sup||sigma||_1 bought: the same two networks with the w_bar
# that the former 1 ms estimate (reconstructed in Python) allowed within B, and with the w_bar
# of the current T/20000 estimate; and the previous design with UNCERT_FACTOR x its w_bar.
header "3b. sup‖σ‖₁ estimated on a 1 ms grid (as snarc did before) vs on T/20000 (now), same budget B"
wo=$("$PY" "$tmp/recon.py" oldw arc_length "$L" "$W")
DIAG="$SHIP" row "width $W, w̄ = $wo (1 ms estimate)" "wbar=$wo"
row "width $W, w̄ = $SHIP_WBAR (T/20000 estimate, shipped)" keep
wo=$("$PY" "$tmp/recon.py" oldw arc_length "$L" "$PREV_WIDTH")
DIAG="arc_length|$L|$PREV_WIDTH" row "width $PREV_WIDTH, w̄ = $wo (1 ms estimate; previous design)" "wbar=$wo" --set "$NET.width=$PREV_WIDTH"
row "width $PREV_WIDTH, re-budgeted (T/20000 estimate)" budget --set "$NET.width=$PREV_WIDTH"
wu=$(floor3 "$(mul "$wo" "$UNCERT_FACTOR")")
DIAG="arc_length|$L|$PREV_WIDTH" row "width $PREV_WIDTH, w̄ = $wu ($UNCERT_FACTOR × the previous design's; uncertified, for reference)" "wbar=$wu" --set "$NET.width=$PREV_WIDTH" --set "$C.allow_uncertified=true"

header "4a. Number of centres ℓ, width ∝ 1/ℓ ($W · $L/ℓ, constant overlap along the path)"
for f in 0.25 0.5 1 2 4; do
  l=$(mul "$L" $f); w=$("$PY" -c "print(f'{round($W * $L / $l, 6):g}')")
  if [[ $f == 1 ]]; then
    row "ℓ = $l, width $w (shipped)" keep
  else
    DIAG="arc_length|$l|$w" row "ℓ = $l, width $w" budget --set "$NET.count=$l" --set "$NET.width=$w"
  fi
done

header "4b. Number of centres ℓ, width fixed at $W"
for f in 0.25 0.5 1 2 4; do
  l=$(mul "$L" $f)
  if [[ $f == 1 ]]; then
    row "ℓ = $l, width $W (shipped)" keep
  else
    DIAG="arc_length|$l|$W" row "ℓ = $l, width $W" budget --set "$NET.count=$l"
  fi
done

header "5. Learning rate Γ_W (w̄ as shipped)"
for f in 0 0.1 0.25 1 5; do
  g=$(mul "$G" $f)
  tag=""; [[ $f == 1 ]] && tag=" (shipped)"; [[ $f == 0 ]] && tag=" (= eq29_no_network_share)"
  row "Γ_W = $g$tag" keep --set "$C.Gamma_W=$g"
done

header "6. Run length (e_f over the final $WINDOW s; w̄ as shipped)"
for f in 0.333333 0.666667 1 2; do
  d=$("$PY" -c "print(f'{round($DURATION * $f):g}')")
  tag=""; [[ $f == 1 ]] && tag=" (shipped)"
  row "$d s$tag" keep --set "timing.duration=$d"
done

header "7. Weight set at the same certificate"
row "box \\|W_ik\\| ≤ w̄ (bound w̄ · sup‖σ‖₁, shipped)" keep
row "row ball ‖W_i‖₂ ≤ w̄ (bound w̄ · sup‖σ‖₂)" budget --set "$C.projection.kind=row_ball"
row "Frobenius ‖W‖_F ≤ w̄ (bound w̄ · sup‖σ‖₂)" budget --set "$C.projection.kind=frobenius"
wu=$(floor3 "$(mul "$SHIP_WBAR" "$UNCERT_FACTOR")")
DIAG="$SHIP" row "box, w̄ = $wu ($UNCERT_FACTOR × shipped; uncertified, for reference)" "wbar=$wu" --set "$C.allow_uncertified=true"

# 8. Why: what the box set lets the network deliver where joint 1 needs the most voltage.
# The box certificate charges w_bar * sup_t ||sigma(x_d(t))||_1 (snarc's sup adds a Lipschitz
# allowance for its sampling step T/20000), but at time t the network output is at most
# w_bar * ||sigma(x_d(t))||_1. This section rebuilds the design in Python (same path, inverse
# kinematics, auto scaling, centre placement and Gaussians; derivatives by finite differences),
# evaluates ||sigma||_1 at the joint-1 speed peak t*, and checks its certified sup against
# snarc's (from the probe runs). It also reads where |e_1| peaks in each run's final window.
echo
echo "### 8. Network capacity at the joint-1 demand peak (box set; reconstruction in Python)"
echo
echo "cap(t*) = w̄ · ‖σ(x_d(t*))‖₁ is the most the network can add at the speed peak t* of joint 1;"
echo "shortfall = joint-1 demand peak of table 0 − cap(t*), and shortfall / (K1·Λ) with K1·Λ = $SHIP_K1 · $SHIP_LAMBDA V/rad"
echo "is the error the saturated feedback needs to make it up near zero error. sup‖σ‖₁: sampled on"
echo "snarc's grid (T/20000), certified = sampled + Lipschitz allowance (Python), snarc = what snarc"
echo "charges (from the probe runs), 1 ms = the certified estimate as snarc made it before, on a 1 ms grid (Python)."
echo "The last two columns read the run's series: where |e₁| peaks in the final window, and the largest"
echo "|e₁| farther than 0.5 s from t*."
echo
"$PY" "$tmp/recon.py" table "$tmp/diag.txt" "$DEMAND1" "$SHIP_K1" "$SHIP_LAMBDA" "$DURATION" "$WINDOW"
echo "network-study: $((n + 2)) runs + probes done" >&2
