# bench_transitions: thesis ch. 3 Table 1 (search and post-processing rows) and the quality
# of planned transitions against plain shortest paths, straight lines and a ray-cast jump
# camera, over random start/end/focus triples. Plain program, markdown out.
add_executable(bench_transitions bench_transitions.cpp)
target_link_libraries(bench_transitions PRIVATE osgCamCtl camctl_levels camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI): one small scene, a coarse roadmap.
  add_test(NAME bench_transitions_smoke
    COMMAND bench_transitions ${PROJECT_SOURCE_DIR}/media/scenes/house.osgt --spheres 150
            --triples 5)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_transitions_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "Spheres in the largest free part \\| [0-9]+ \\|.*Median \\[ms\\] \\| [0-9.]+ \\|")
endif()
