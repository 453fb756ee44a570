# Ray casts on an OpenArena level: camctl::CollisionScene (1 thread, all cores) against a
# plain btCollisionWorld::rayTest loop. Plain program, markdown out.
add_executable(bench_rays bench_rays.cpp)
target_link_libraries(bench_rays PRIVATE camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI); the cache lives in the build tree.
  add_test(NAME bench_rays_smoke
    COMMAND bench_rays --rays 2000 --runs 1 --cache ${CMAKE_CURRENT_BINARY_DIR}/openarena-cache)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_rays_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "CollisionScene::closestHits \\| 1 \\| [0-9]+ \\| [0-9.]+ \\|")
endif()
