#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite: Release, then again under AddressSanitizer +
# UBSan (asan preset), then each libFuzzer target for a short fixed time.
# SNARC_FUZZ_SECONDS (default 30) sets the fuzzing time per target; SNARC_SKIP_ASAN=1 and
# SNARC_SKIP_FUZZ=1 skip those stages for a quick local run. A fuzz input that runs longer than
# 60 s fails the stage (a hang is a bug, found by fuzz_scenario once; the largest construction a
# scenario may ask for, 1e7 samples, took 11 s of CPU in Release).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== Release build and tests"
cmake --preset release
cmake --build --preset release
ctest --preset release -j2

if [ "${SNARC_SKIP_ASAN:-0}" != "1" ]; then
  echo "== AddressSanitizer + UBSan build and tests"
  cmake --preset asan
  cmake --build --preset asan
  ctest --preset asan -j2
fi

if [ "${SNARC_SKIP_FUZZ:-0}" != "1" ]; then
  echo "== libFuzzer targets, ${SNARC_FUZZ_SECONDS:-30} s each"
  cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DSNARC_BUILD_FUZZERS=ON -DSNARC_BUILD_TESTS=OFF -DSNARC_SRC_AREAS="plant;mujoco;sim;report;io;studies;tune" -DSNARC_BUILD_PYTHON=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3 > build/fuzz-configure.log
  cmake --build build/fuzz -j2 --target fuzz_step fuzz_fast_step fuzz_scenario
  mkdir -p build/fuzz/corpus/step build/fuzz/corpus/fast_step build/fuzz/corpus/scenario
  build/fuzz/fuzz/fuzz_step -max_total_time="${SNARC_FUZZ_SECONDS:-30}" -timeout=60 -print_final_stats=1 build/fuzz/corpus/step 2>&1 | tail -4
  build/fuzz/fuzz/fuzz_fast_step -max_total_time="${SNARC_FUZZ_SECONDS:-30}" -timeout=60 -print_final_stats=1 build/fuzz/corpus/fast_step 2>&1 | tail -4
  build/fuzz/fuzz/fuzz_scenario -max_total_time="${SNARC_FUZZ_SECONDS:-30}" -timeout=60 -print_final_stats=1 -max_len=8192 \
    build/fuzz/corpus/scenario scenarios tests/io/bad_scenarios 2>&1 | tail -4
fi
echo "All test stages passed."
