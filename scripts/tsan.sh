#!/usr/bin/env bash
# The thread-sanitizer stage of scripts/test.sh (#17): the core library and its planner
# suite built with clang -fsanitize=thread into build-tsan/, then the tests that run the
# dynamic planner's thread against the caller's (DynamicPlanner, dynamic occluders, risk
# prediction, the planning scenes). Any data race fails the stage. TBB's pool is not
# instrumented, so parallelFor runs serially in this build (core/.../ParallelFor.h).
# Usage: scripts/tsan.sh   (needs clang and libclang-rt-14-dev, as scripts/install-deps.sh installs)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-tsan
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" "${launcher[@]}" \
  -DCAMCTL_SANITIZE=thread -DCAMCTL_BUILD_BENCH=OFF -DCAMCTL_BUILD_TOOLS=OFF >/dev/null
ninja -C "$build" -j"$(nproc)" test_core_planning
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
filter='DynamicPlanner*:DynamicOccluders*:RiskPredictor*:Occluder*'
echo "== test_core_planning ($filter) under ThreadSanitizer"
"$build/bin/test_core_planning" --gtest_filter="$filter" --gtest_brief=1
echo "thread sanitizer passed"
