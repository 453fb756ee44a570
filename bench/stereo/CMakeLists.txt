# Stereo (thesis ch. 4): Table 2 content scaling matrix and per-frame solve cost
# (bench_stereo, core only), and the rendered fly-through of the town and an OpenArena map
# with the Fig. 11 / Fig. 16 analogs and the min-max reduction cost
# (bench_stereo_flythrough, camctl-view's stereo path in tools/common).
add_executable(bench_stereo bench_stereo.cpp)
target_link_libraries(bench_stereo PRIVATE camctl_core camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI).
  add_test(NAME bench_stereo_smoke COMMAND bench_stereo --runs 1 --calls 10)
endif()

add_executable(bench_stereo_flythrough bench_stereo_flythrough.cpp FlyThrough.cpp)
target_link_libraries(bench_stereo_flythrough PRIVATE camctl_common camctl_warnings)
target_compile_definitions(bench_stereo_flythrough PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CAMCTL_BUILD_TESTS)
  # Smoke run on a tiny input: a 10 x 10 x 4 room (inward faces) written here, one wall,
  # 160x90, no OpenArena map, no gnuplot. OSG's obj reader turns OBJ's y-up into z-up
  # ((x, y, z) -> (x, -z, y)), so the room's height is OBJ's y.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/smoke-room.obj
    "v 0 0 0\nv 10 0 0\nv 10 0 -10\nv 0 0 -10\nv 0 4 0\nv 10 4 0\nv 10 4 -10\nv 0 4 -10\n"
    "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 4 3 7 8\nf 1 4 8 5\nf 2 6 7 3\n")
  add_test(NAME bench_stereo_flythrough_smoke
    COMMAND bench_stereo_flythrough --out ${CMAKE_CURRENT_BINARY_DIR}/smoke --size 160x90
      --scene ${CMAKE_CURRENT_BINARY_DIR}/smoke-room.obj --no-map --walls 1 --hold 0.5
      --reduction-sizes 64x36 --reduction-frames 2 --no-plot)
  set_tests_properties(bench_stereo_flythrough_smoke PROPERTIES TIMEOUT 300)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_stereo_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "\\| PC \\| [^\n]*\\[-8.0, 14.0\\] ok")
  set_tests_properties(bench_stereo_flythrough_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "\\| smoke-room \\| [0-9]+ \\|")
endif()
