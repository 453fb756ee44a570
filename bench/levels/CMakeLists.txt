# bench_levels: issue #18's free-space Must on every OpenArena map (the seeded roadmap on the
# level's brushes, opaque faces and spawn points; spawn-connected spheres touching the level's
# box), with Δx, dropped share and build time. Plain program, markdown out.
add_executable(bench_levels bench_levels.cpp)
target_link_libraries(bench_levels PRIVATE osgCamCtl camctl_levels camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS AND (NOT CAMCTL_OPTIONAL_TEST_DATA OR
                           EXISTS /usr/share/games/openarena/baseoa))
  # Smoke run only (benchmarks are not timed in CI): one map, a coarse roadmap. It needs the
  # OpenArena data, a declared test dependency (scripts/install-deps.sh; an optional-data
  # build without it leaves the smoke run out).
  add_test(NAME bench_levels_smoke COMMAND bench_levels oa_dm1 --spheres 300)
  set_tests_properties(bench_levels_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "\\| oa_dm1 \\| [0-9]+ \\([0-9]+\\) \\| [0-9]+ / [0-9]+ \\|.*1 of 1 maps loaded")
endif()
