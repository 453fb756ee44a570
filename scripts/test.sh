#!/usr/bin/env bash
# What CI runs (README "Reliability"): installs the dependencies, builds camctl (Release),
# runs the whole test suite, then the sanitizer stages: libFuzzer with ASan and UBSan on
# every file reader (scripts/fuzz.sh, 20 s a target, in the clang build build-asan/) and
# ThreadSanitizer on the planner's threads (scripts/tsan.sh). scripts/asan.sh runs the
# whole suite under ASan, UBSan and LeakSanitizer; it is not part of this command yet.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
scripts/fuzz.sh 20
scripts/tsan.sh
