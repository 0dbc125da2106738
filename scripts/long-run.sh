#!/usr/bin/env bash
# The long run of docs/reliability.md: the paper scenario's eq29 controller for a simulated
# hour (or SECONDS given as the first argument) at its sample rate; checks that W_hat and
# alpha_hat stay in their sets, the errors stay bounded and nothing becomes non-finite.
# Needs a Release build (bash scripts/run-tests.sh, or cmake --preset release && cmake --build --preset release).
set -euo pipefail
cd "$(dirname "$0")/.."
SNARC_SOURCE_DIR="$PWD" SNARC_LONG_RUN_SECONDS="${1:-3600}" \
  build/release/tests/io/test_io_paper_scenario --gtest_filter='*LongRun*'
