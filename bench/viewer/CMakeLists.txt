# bench_viewer: camctl-viewer's frame time in a real window (Xvfb) against camctl-view's
# headless path, same model and size, same run (issue 16 Must: ≤ 1.5×). It runs both
# programs as processes (tests/support's ToolProcess and XvfbDisplay).
if(NOT TARGET camctl-viewer OR NOT TARGET camctl-view)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
add_executable(bench_viewer bench_viewer.cpp)
target_include_directories(bench_viewer PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench_viewer PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CAMCTL_VIEWER="$<TARGET_FILE:camctl-viewer>" CAMCTL_VIEW="$<TARGET_FILE:camctl-view>")
target_link_libraries(bench_viewer PRIVATE camctl_common camctl_warnings)
add_dependencies(bench_viewer camctl-viewer camctl-view)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI): a tiny window, a few frames.
  add_test(NAME bench_viewer_smoke COMMAND bench_viewer --size 64x48 --frames 3 --runs 1)
  set_tests_properties(bench_viewer_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| ratio viewer / view \\| Must ≤ 1\\.5 \\| [0-9.]+ \\|")
endif()
