#!/usr/bin/env bash
# Configures build-asan/, the address and undefined-behaviour sanitizer build that
# scripts/asan.sh tests and scripts/fuzz.sh fuzzes: clang, the whole project (libraries,
# plugins, tools, tests, benchmarks and the libFuzzer targets of fuzz/) instrumented with
# -fsanitize=fuzzer-no-link,address,undefined at -O1 with line tables and assertions on
# (fuzz/FuzzFlags.cmake).
# Needs clang and libclang-rt-14-dev, as scripts/install-deps.sh installs.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  '-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only' -DCMAKE_CXX_COMPILER=clang++ \
  "${launcher[@]}" -DCAMCTL_BUILD_FUZZERS=ON >/dev/null
