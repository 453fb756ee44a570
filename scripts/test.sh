#!/usr/bin/env bash
# What CI runs (README "Reliability"): installs the dependencies, then
#  1. scripts/asan.sh: the whole project built with clang under AddressSanitizer and
#     UndefinedBehaviorSanitizer (build-asan/), and the whole test suite run in it, with
#     LeakSanitizer;
#  2. scripts/fuzz.sh 20: libFuzzer on every file reader, in the same build, 20 s a target;
#  3. scripts/tsan.sh: ThreadSanitizer on the planner's threads (build-tsan/).
# The Release build of the demo (scripts/build.sh, build/) is the same code compiled by gcc;
# `ctest --test-dir build` runs the same suite there.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/asan.sh
scripts/fuzz.sh 20
scripts/tsan.sh
