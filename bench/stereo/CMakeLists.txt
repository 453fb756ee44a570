# Stereo (thesis ch. 4): Table 2 content scaling matrix and per-frame solve cost.
add_executable(bench_stereo bench_stereo.cpp)
target_link_libraries(bench_stereo PRIVATE camctl_core camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI).
  add_test(NAME bench_stereo_smoke COMMAND bench_stereo --runs 1 --calls 10)
endif()
