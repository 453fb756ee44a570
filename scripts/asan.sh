#!/usr/bin/env bash
# The address and undefined-behaviour sanitizer stage of scripts/test.sh (#17): builds
# build-asan/ (scripts/configure-asan.sh: clang, -fsanitize=address,undefined over the
# whole project) and runs the whole ctest suite in it, the tools the tests start included,
# under AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer
# (scripts/sanitizer-options.sh). Any finding fails the test that made it.
# Usage: scripts/asan.sh [CTEST ARGS...]   (e.g. -R CamctlView)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/configure-asan.sh
ninja -C build-asan -j"$(nproc)"
source scripts/sanitizer-options.sh
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" "$@"
echo "address and undefined-behaviour sanitizers passed"
