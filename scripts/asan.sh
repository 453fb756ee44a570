#!/usr/bin/env bash
# The address and undefined-behaviour sanitizer stage of scripts/test.sh (#17): builds
# build-asan/ (scripts/configure-asan.sh: clang, -fsanitize=address,undefined over the
# whole project) and runs ctest in it, the tools the tests start included, under
# AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer
# (scripts/sanitizer-options.sh). Any finding fails the test that made it.
# Usage: scripts/asan.sh [PART...]   the whole suite, or only the suites of the named parts
#   (the ctest labels: core sim nodes levels plugin tools ar ar_app examples), e.g.
#   scripts/asan.sh core plugin tools ar_app
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/configure-asan.sh
source scripts/sanitizer-options.sh
if (($# == 0)); then
  ninja -C build-asan -j"$(nproc)"
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)"
  echo "address and undefined-behaviour sanitizers passed (whole suite)"
  exit 0
fi
targets=() labels=""
for part in "$@"; do
  targets+=("camctl_tests_$part")
  labels+="${labels:+|}$part"
done
ninja -C build-asan -j"$(nproc)" "${targets[@]}"
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -L "^($labels)\$"
echo "address and undefined-behaviour sanitizers passed ($*)"
