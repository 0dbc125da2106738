#!/usr/bin/env bash
# What the output costs (issue 17 "output that costs little", issue 15 point 4), not in CI:
#  1. a 60 s paper `compare` (the default scenario, 7 controllers) and a 60 s 6-DOF `compare`
#     (builtin:ur5e6, MuJoCo, 4 controllers) with default options: bytes on disk (series and
#     the reference file, report.html, SVG and PNG figures), wall and CPU time without -o and with it, so the share
#     of the run spent writing (with the figures, and without them: PATH without gnuplot);
#  2. peak RSS of one controller (eq29) with -o at 60 s and 600 s.
# With BEFORE=/path/to/other/snarc, every measurement alternates the two binaries and both are
# reported (BEFORE first); REPEAT=N (default 3) runs each N times and reports the medians.
# Usage: [BEFORE=snarc] [REPEAT=3] bash scripts/bench-series.sh [path/to/snarc] [scratch folder] [extra snarc options...]
# (extra options, e.g. --series-format csv, go to every run that writes).
set -euo pipefail
SNARC=$(readlink -f "${1:-build/release/bin/snarc}")
W=${2:-$(mktemp -d)}
shift $(( $# > 2 ? 2 : $# ))
EXTRA=("$@")
REPEAT=${REPEAT:-3}
BINS=("$SNARC")
NAMES=(this)
if [ -n "${BEFORE:-}" ]; then
  BINS=("$(readlink -f "$BEFORE")" "$SNARC")
  NAMES=(before after)
fi
mkdir -p "$W"

# Runs a command; prints "wall user+sys maxrss_kib" (GNU time; children included).
timed() {
  /usr/bin/time -f "%e %U %S %M" -o "$W/time" "$@" > /dev/null 2> "$W/err" || { cat "$W/err" >&2; exit 1; }
  awk '{printf "%s %.2f %s\n", $1, $2 + $3, $4}' "$W/time"
}
# Median of the numbers on stdin.
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
load() { cut -d' ' -f1 /proc/loadavg; }
bytes_of() { { cat "$@" 2>/dev/null || true; } | wc -c; }  # missing files count 0

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for b in "${!BINS[@]}"; do echo "snarc (${NAMES[$b]}): ${BINS[$b]}"; done
echo "medians of $REPEAT runs; CPU = user + system of snarc and its children (gnuplot)"
echo
echo "| run | snarc | no -o: wall / CPU s | -o: wall / CPU s | writing share wall / CPU | -o no figures: wall / CPU s | share wall / CPU | on disk MB | series MB | report.html MB | SVG MB | PNG MB | load 1 min |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
measure() {
  local label=$1; shift
  local l0; l0=$(load)
  rm -f "$W"/m[01].[012] "$W"/s[01]
  for ((i = 0; i < REPEAT; ++i)); do
    for b in "${!BINS[@]}"; do
      rm -rf "$W/out" "$W/out_nofig"
      timed "${BINS[$b]}" "$@" >> "$W/m$b.0"
      timed "${BINS[$b]}" "$@" "${EXTRA[@]}" -o "$W/out" >> "$W/m$b.1"
      timed env PATH=/nonexistent "${BINS[$b]}" "$@" "${EXTRA[@]}" -o "$W/out_nofig" >> "$W/m$b.2"
      if [ "$i" = 0 ]; then
        echo "$(du -sb "$W/out" | cut -f1) $(bytes_of "$W/out"/series_* "$W/out"/reference.*) $(bytes_of "$W/out/report.html") $(bytes_of "$W/out"/*.svg) $(bytes_of "$W/out"/*.png)" > "$W/s$b"
      fi
    done
  done
  for b in "${!BINS[@]}"; do
    local w0 c0 w1 c1 w2 c2
    w0=$(cut -d' ' -f1 "$W/m$b.0" | median); c0=$(cut -d' ' -f2 "$W/m$b.0" | median)
    w1=$(cut -d' ' -f1 "$W/m$b.1" | median); c1=$(cut -d' ' -f2 "$W/m$b.1" | median)
    w2=$(cut -d' ' -f1 "$W/m$b.2" | median); c2=$(cut -d' ' -f2 "$W/m$b.2" | median)
    read -r disk series html svg png < "$W/s$b"
    awk -v l="$label" -v bin="${NAMES[$b]}" \
        -v w0="$w0" -v c0="$c0" -v w1="$w1" -v c1="$c1" -v w2="$w2" -v c2="$c2" -v d="$disk" -v s="$series" -v h="$html" \
        -v v="$svg" -v p="$png" -v ld="$l0 → $(load)" 'BEGIN {
      printf "| %s | %s | %.2f / %.2f | %.2f / %.2f | %.0f %% / %.0f %% | %.2f / %.2f | %.0f %% / %.0f %% | %.1f | %.1f | %.2f | %.2f | %.2f | %s |\n",
        l, bin, w0, c0, w1, c1, 100 * (w1 - w0) / w1, 100 * (c1 - c0) / c1, w2, c2, 100 * (w2 - w0) / w2, 100 * (c2 - c0) / c2,
        d / 1e6, s / 1e6, h / 1e6, v / 1e6, p / 1e6, ld }'
    rm -f "$W/m$b".* "$W/s$b"
  done
}
measure "paper compare, 60 s" compare
measure "ur5e6 compare, 60 s" compare builtin:ur5e6 --set timing.duration=60

echo
echo "| one controller (eq29), -o, figures skipped | snarc | wall s | CPU s | peak RSS MB | series MB |"
echo "|---|---|---:|---:|---:|---:|"
for d in 60 600; do
  for b in "${!BINS[@]}"; do
    rm -rf "$W/rss"
    read -r w c m < <(timed env PATH=/nonexistent "${BINS[$b]}" run builtin:paper_scara --controller eq29 --set timing.duration=$d "${EXTRA[@]}" -o "$W/rss")
    s=$(bytes_of "$W/rss"/series_* "$W/rss"/reference.*)
    awk -v d="$d" -v bin="${NAMES[$b]}" -v w="$w" -v c="$c" -v m="$m" -v s="$s" 'BEGIN { printf "| %d s | %s | %.2f | %.2f | %.1f | %.1f |\n", d, bin, w, c, m / 1024, s / 1e6 }'
  done
done
rm -rf "$W/out" "$W/out_nofig" "$W/rss"
