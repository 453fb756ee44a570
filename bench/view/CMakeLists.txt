# bench_view: frame times of camctl-view's rendering path per model (markdown table).
# The rendering path is tools/common's (the one camctl-view renders with), not a copy.
add_executable(bench_view bench_view.cpp TriangleCounter.cpp)
target_link_libraries(bench_view PRIVATE camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI), on a one-quad model written here.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/smoke-quad.obj
    "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 2 3 4\n")
  add_test(NAME bench_view_smoke
    COMMAND bench_view --size 64x48 --frames 3 ${CMAKE_CURRENT_BINARY_DIR}/smoke-quad.obj)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_view_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "smoke-quad.obj \\| 2 \\| [0-9.]+ \\| [0-9.]+ \\|")
endif()
