#!/usr/bin/env bash
# Sets up, builds (Release) and runs the main job on the built-in default scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
mkdir -p out
./build/release/bin/snarc compare -o out/paper_scara
