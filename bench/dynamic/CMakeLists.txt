# bench_dynamic: the dynamic scenarios of thesis ch. 3 §4 (Fig. 16–19) with real Bullet
# worlds: focus-hidden share, collisions, replanning latency, follow-camera cost and the
# incremental occluder update. Plain program, markdown out.
add_executable(bench_dynamic bench_dynamic.cpp)
target_link_libraries(bench_dynamic PRIVATE osgCamCtl camctl_common camctl_scenarios camctl_warnings)
target_compile_definitions(bench_dynamic PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI): the analytic halls, no pacing.
  add_test(NAME bench_dynamic_smoke COMMAND bench_dynamic --trials 0 --pace 0.002)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_dynamic_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "hall: door closes \\(Fig. 17\\) \\| dynamic planner \\| 1 \\| [0-9]+ \\| [0-9]+ \\|")
endif()
