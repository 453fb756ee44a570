# Ray casts on an OpenArena level: camctl::CollisionScene (1 thread, all cores) against a
# plain btCollisionWorld::rayTest loop. Plain program, markdown out.
add_executable(bench_rays bench_rays.cpp)
target_link_libraries(bench_rays PRIVATE camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI); the cache lives in the build tree.
  add_test(NAME bench_rays_smoke
    COMMAND bench_rays --rays 2000 --runs 1 --cache ${CMAKE_CURRENT_BINARY_DIR}/openarena-cache)
endif()
