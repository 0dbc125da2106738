#!/usr/bin/env bash
# Regenerates docs/saturation-study.md's numbers and heat maps: the study of when the
# saturation of eq. (29) matters, as data (scenarios/studies/saturation.yaml) run by
# `snarc sweep --study`, then heat maps from its compare.csv / terms.csv
# (scripts/saturation_study.py). Usage: scripts/saturation-study.sh [OUT] [--quick | --draws K ...]
# (extra arguments go to snarc sweep; --quick is the few-second CTest version).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/saturation_study}
shift || true
bin=./build/release/bin/snarc
[[ -x $bin ]] || { echo "build first: cmake --build build/release --target snarc" >&2; exit 2; }
"$bin" sweep --study scenarios/studies/saturation.yaml --threads 0 -o "$out" "$@" > /dev/null
/usr/bin/python3 scripts/saturation_study.py "$out"
echo "wrote $out/compare.md, compare.csv, terms.csv, sweep.* and $out/heatmap_*.png, terms.png"
