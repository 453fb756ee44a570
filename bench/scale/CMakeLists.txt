# bench_scale: issue #18 part 5, ch. 3 Table 1 against the sphere count (3000, 10000, 30000)
# on the largest OpenArena levels: precomputation split, memory, search and post-processing.
# Plain program, markdown out, a gnuplot data file for scale.gp.
add_executable(bench_scale bench_scale.cpp)
target_link_libraries(bench_scale PRIVATE osgCamCtl camctl_levels camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI): one small scene, two tiny budgets.
  add_test(NAME bench_scale_smoke
    COMMAND bench_scale ${PROJECT_SOURCE_DIR}/media/scenes/house.osgt --spheres 100,200
            --triples 3)
  set_tests_properties(bench_scale_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "\\| house \\| 200 \\| [0-9]+ \\| [0-9.]+ \\| [0-9]+ \\|")
endif()
