# Color balancing benchmark (thesis ch. 5 §3, Fig. 9): field build and evaluation vs the
# affine baseline and un-normalized RBF, and 3D LUT baking. Plain program, markdown out.
add_executable(bench_color ColorBench.cpp)
target_link_libraries(bench_color PRIVATE camctl_core camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI).
  add_test(NAME bench_color_smoke COMMAND bench_color --quick)
endif()
