#!/usr/bin/env bash
# What CI runs (README "Reliability"): installs the dependencies, builds camctl (Release),
# runs the whole test suite, then the sanitizer stages in the clang build build-asan/: the
# suites of core, plugin, every CLI (tools, ar_app) under ASan, UBSan and LeakSanitizer
# (scripts/asan.sh; with no arguments it runs the whole suite, about 40 min on 2 cores),
# libFuzzer on every file reader (scripts/fuzz.sh, 20 s a target), and ThreadSanitizer on
# the planner's and the manipulators' threads (scripts/tsan.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
scripts/asan.sh core plugin tools ar_app
scripts/fuzz.sh 20
scripts/tsan.sh
