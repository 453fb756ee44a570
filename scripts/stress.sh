#!/usr/bin/env bash
# Repeated runs under CPU load (#17 "no silent green"): `stress -c CORES` keeps every core
# busy while ctest runs the tests in build/ N times in a row (ctest --repeat until-fail:N),
# so a test that leans on real-time pacing — a planner thread, a draw thread, a window, a
# child process, a clock — fails here instead of on a busy CI machine.
# Usage: scripts/stress.sh [--timing] [N [CTEST-ARGS...]]   (N defaults to 20; CTEST-ARGS, e.g.
#   -E REGEX, narrow the selection further)
#   --timing  only the suites whose source starts a thread, waits on a clock, drives a
#             window or a viewer, or runs a planner thread (found by grepping tests/, so a
#             new such test joins by itself); the others are single-threaded and seeded, so
#             one pass says what twenty would.
set -euo pipefail
cd "$(dirname "$0")/.."
timing=0
if [[ "${1:-}" == --timing ]]; then
  timing=1
  shift
fi
repeat="${1:-20}"
(($#)) && shift
cores="$(nproc)"

filter=()
if ((timing)); then
  pattern='sleep_for|wait_for|wait_until|steady_clock|std::thread|std::async|DynamicPlanner|setRunning|frame\(\)'
  mapfile -t files < <(grep -rlE "$pattern" tests --include='*.cpp' | grep -vE '^tests/(support|consumer)/')
  suites="$(grep -hoE '(TEST|TEST_F|TEST_P)\( *[A-Za-z0-9_]+' "${files[@]}" | sed -E 's/.*\( *//' |
    sort -u | paste -sd'|')"
  filter=(-R "^(${suites})\\.")
fi

command -v stress >/dev/null || { echo "stress.sh: Debian's stress is not installed" >&2; exit 2; }
stress -c "$cores" -q &
load=$!
trap 'kill "$load" 2>/dev/null; wait "$load" 2>/dev/null || true' EXIT
ctest --test-dir build --output-on-failure -j"$cores" --repeat until-fail:"$repeat" \
  "${filter[@]}" "$@"
echo "stress: every selected test passed $repeat runs in a row under stress -c $cores"
