#!/usr/bin/env bash
# The thread-sanitizer stage of scripts/test.sh (#17): the core library, the node kit and
# their planner suites built with clang -fsanitize=thread into build-tsan/, then the tests
# that run the dynamic planner's thread against the caller's: DynamicPlanner, dynamic
# occluders, risk prediction (core), and the manipulators that own a planner thread and
# queue its occlusion maps to the draw thread (TransitionManipulator, Follow-, Spectator-,
# PlannedCameraManipulator, NodeOccluder, the dynamic scenarios of ch. 3 §4). Any data race
# fails the stage. TBB's pool is not instrumented, so parallelFor runs serially in this
# build (core/.../ParallelFor.h); OSG and Mesa are not instrumented either, so a race
# inside them is not seen, while our accesses on both sides of the queue are.
# Usage: scripts/tsan.sh   (needs clang and libclang-rt-14-dev, as scripts/install-deps.sh installs)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-tsan
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" "${launcher[@]}" \
  -DCAMCTL_SANITIZE=thread -DCAMCTL_BUILD_BENCH=OFF -DCAMCTL_BUILD_TOOLS=OFF >/dev/null
ninja -C "$build" -j"$(nproc)" test_core_planning test_nodes_planning
# tests/sanitizers/tsan.supp: races inside Mesa's uninstrumented driver only.
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/sanitizers/tsan.supp ${TSAN_OPTIONS:-}"
run() {  # BINARY FILTER
  echo "== $1 ($2) under ThreadSanitizer"
  "$build/bin/$1" --gtest_filter="$2" --gtest_brief=1
}
run test_core_planning 'DynamicPlanner*:DynamicOccluders*:RiskPredictor*:Occluder*'
run test_nodes_planning 'TransitionManipulator*:FollowManipulator*:SpectatorManipulator*:PlannedCameraManipulator*:NodeOccluder*:DynamicScenarios*:DynamicBadInput*'
echo "thread sanitizer passed"
