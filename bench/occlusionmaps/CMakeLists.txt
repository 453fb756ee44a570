# Occlusion maps (thesis ch. 3 §2.2, §3.1): cost per map of the GPU renderer (synchronous
# through its own context, and queued through a rendered frame) against the CPU ray caster
# on the same views, with their pixel agreement.
add_executable(bench_occlusion_maps bench_occlusion_maps.cpp)
target_link_libraries(bench_occlusion_maps PRIVATE osgCamCtl camctl_levels camctl_common camctl_warnings
  Threads::Threads)
target_compile_definitions(bench_occlusion_maps PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI).
  add_test(NAME bench_occlusion_maps_smoke COMMAND bench_occlusion_maps --maps 4 --size 16
    --cell 5)
  set_tests_properties(bench_occlusion_maps_smoke PROPERTIES TIMEOUT 300)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_occlusion_maps_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "CPU ray casting \\(grid, exact triangles\\) \\| [0-9.]+ \\|")
endif()
