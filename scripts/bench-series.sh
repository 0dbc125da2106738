#!/usr/bin/env bash
# What the output costs (issue 17 "output that costs little", issue 15 point 4), not in CI:
#  1. a 60 s paper `compare` (the default scenario, 7 controllers) and a 60 s 6-DOF `compare`
#     (builtin:ur5e6, MuJoCo, 4 controllers) with default options: bytes on disk, wall and CPU
#     time without -o and with it, so the share of the run spent writing (with the figures,
#     and without them: PATH without gnuplot);
#  2. peak RSS of one controller (eq29) with -o at 60 s and 600 s.
# Usage: bash scripts/bench-series.sh [path/to/snarc] [scratch folder] [extra snarc options...]
# (extra options, e.g. --series-format csv, go to every run that writes).
set -euo pipefail
SNARC=$(readlink -f "${1:-build/release/bin/snarc}")
W=${2:-$(mktemp -d)}
shift $(( $# > 2 ? 2 : $# ))
EXTRA=("$@")
mkdir -p "$W"

# Runs a command; prints "wall user+sys maxrss_kib" (GNU time; children included).
timed() {
  /usr/bin/time -f "%e %U %S %M" -o "$W/time" "$@" > /dev/null 2> "$W/err" || { cat "$W/err" >&2; exit 1; }
  awk '{printf "%s %.2f %s\n", $1, $2 + $3, $4}' "$W/time"
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "snarc: $SNARC $(cd "$(dirname "$0")" && git rev-parse --short HEAD 2>/dev/null || true)"
echo
echo "| run | no -o: wall s / CPU s | -o: wall s / CPU s | writing share wall / CPU | -o no figures: wall s / CPU s | share wall / CPU | on disk MB | series MB |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
measure() {
  local label=$1; shift
  rm -rf "$W/out" "$W/out_nofig"
  read -r w0 c0 _ < <(timed "$SNARC" "$@")
  read -r w1 c1 _ < <(timed "$SNARC" "$@" "${EXTRA[@]}" -o "$W/out")
  read -r w2 c2 _ < <(timed env PATH=/nonexistent "$SNARC" "$@" "${EXTRA[@]}" -o "$W/out_nofig")
  local bytes series
  bytes=$(du -sb "$W/out" | cut -f1)
  series=$(cat "$W/out"/series_* 2>/dev/null | wc -c)
  awk -v l="$label" -v w0="$w0" -v c0="$c0" -v w1="$w1" -v c1="$c1" -v w2="$w2" -v c2="$c2" -v b="$bytes" -v s="$series" 'BEGIN {
    printf "| %s | %.2f / %.2f | %.2f / %.2f | %.0f %% / %.0f %% | %.2f / %.2f | %.0f %% / %.0f %% | %.1f | %.1f |\n",
      l, w0, c0, w1, c1, 100 * (w1 - w0) / w1, 100 * (c1 - c0) / c1, w2, c2, 100 * (w2 - w0) / w2, 100 * (c2 - c0) / c2, b / 1e6, s / 1e6 }'
}
measure "paper compare, 60 s" compare
measure "ur5e6 compare, 60 s" compare builtin:ur5e6 --set timing.duration=60

echo
echo "| one controller (eq29), -o, figures skipped | wall s | CPU s | peak RSS MB | series MB |"
echo "|---|---:|---:|---:|---:|"
for d in 60 600; do
  rm -rf "$W/rss"
  read -r w c m < <(timed env PATH=/nonexistent "$SNARC" run builtin:paper_scara --controller eq29 --set timing.duration=$d "${EXTRA[@]}" -o "$W/rss")
  s=$(cat "$W/rss"/series_* 2>/dev/null | wc -c)
  awk -v d="$d" -v w="$w" -v c="$c" -v m="$m" -v s="$s" 'BEGIN { printf "| %d s | %.2f | %.2f | %.1f | %.1f |\n", d, w, c, m / 1024, s / 1e6 }'
done
rm -rf "$W/out" "$W/out_nofig" "$W/rss"
