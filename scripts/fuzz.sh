#!/usr/bin/env bash
# The fuzz stage of CI (#17): builds the libFuzzer targets of fuzz/ in the sanitizer build
# build-asan/ (scripts/configure-asan.sh; after scripts/asan.sh they are built already),
# replays every committed corpus (ctest), then fuzzes each reader for SECONDS (default 20)
# on a copy of its corpus, so the committed one stays as it is. Fails on any crash, UB, leak, timeout or OOM, naming the
# target and the input that caused it.
# Usage: scripts/fuzz.sh [SECONDS]   (needs clang and libclang-rt-dev: see fuzz/README.md)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=build-asan
jobs=${CAMCTL_FUZZ_JOBS:-$(nproc)}
# A fixed seed makes a run repeatable: the same binary and corpus mutate the same way, so a
# finding in CI reproduces anywhere. CAMCTL_FUZZ_SEED=0 lets libFuzzer pick one.
# With the seed, a cap on the inputs tried keeps a CI run inside what was fuzzed before
# (faster machines stop at the cap, slower ones at SECONDS); CAMCTL_FUZZ_RUNS=-1: no cap.
seed=${CAMCTL_FUZZ_SEED:-1}
runs=${CAMCTL_FUZZ_RUNS:-200000}

scripts/configure-asan.sh
ninja -C "$build" -j"$jobs" camctl_fuzzers
source scripts/sanitizer-options.sh

# Every committed input, once: yesterday's crashes stay fixed.
ctest --test-dir "$build/fuzz" --output-on-failure -j"$jobs"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=()
while read -r target maxlen; do
  corpus="$work/$target/corpus" artifacts="$work/$target/artifacts/"
  mkdir -p "$corpus" "$artifacts"
  cp -r "fuzz/corpus/$target/." "$corpus/"
  echo "== $target: ${seconds}s, inputs up to $maxlen bytes"
  if ! "$build/bin/$target" "$corpus" -max_total_time="$seconds" -max_len="$maxlen" \
      -rss_limit_mb=2048 -timeout=10 -seed="$seed" -runs="$runs" -print_final_stats=1 -artifact_prefix="$artifacts" \
      >"$work/$target/log" 2>&1; then
    tail -n 60 "$work/$target/log"
    # Keep the crashing inputs where CI can collect them (the work folder is removed).
    mkdir -p "$build/fuzz-artifacts/$target"
    cp "$artifacts"* "$build/fuzz-artifacts/$target/" 2>/dev/null || true
    for input in "$build/fuzz-artifacts/$target"/*; do
      [ -e "$input" ] && echo "FAILED $target: input $input"
    done
    failed+=("$target")
  else
    grep -E '^stat::(number_of_executed_units|new_units_added)' "$work/$target/log" || true
  fi
done <"$build/fuzz/fuzzers.txt"

if ((${#failed[@]})); then
  echo "fuzzing failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzzing passed: no finding in any target (${seconds} s or ${runs} inputs each, seed ${seed})"
