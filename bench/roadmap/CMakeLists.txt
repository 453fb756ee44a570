# bench_roadmap: thesis ch. 3 Table 1 (roadmap sizes and precomputation) for scene files,
# plus ray throughput, the share of rays decided without Bullet and the visibility error
# against a 1024-ray reference. Plain program, markdown out. With Embree (Debian
# libembree-dev) it also traces the same visibility segments with Embree as the ceiling of
# CPU ray throughput; without it the bench builds and skips that row.
add_executable(bench_roadmap bench_roadmap.cpp)
target_link_libraries(bench_roadmap PRIVATE osgCamCtl camctl_levels camctl_common camctl_warnings)
find_package(embree 3 QUIET)
if(embree_FOUND)
  target_link_libraries(bench_roadmap PRIVATE embree)
  target_compile_definitions(bench_roadmap PRIVATE CAMCTL_HAVE_EMBREE=1)
else()
  message(STATUS "bench_roadmap: Embree not found (libembree-dev), the Embree peer is skipped")
endif()
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI): the built-in analytic scene, tiny.
  add_test(NAME bench_roadmap_smoke
    COMMAND bench_roadmap --dx 8 --vis-distance 0.3 --reference-pairs 20 --reference-rays 64
            --peer-pairs 50)
  # The table's rows, with the visibility error as a number.
  set_tests_properties(bench_roadmap_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "Rays/s \\[M\\] \\| [0-9.]+ \\|.*Mean abs\\(p - p_ref\\) \\| [0-9.]+ \\(20 pairs\\)")
  add_test(NAME bench_roadmap_rejects_bad_options COMMAND bench_roadmap --dx 1 --spheres 4)
  set_tests_properties(bench_roadmap_rejects_bad_options PROPERTIES
    PASS_REGULAR_EXPRESSION "^bench_roadmap: --dx excludes --spheres\n$")
endif()
