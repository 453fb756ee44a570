# tests/support: what the test suites and the benchmarks share. Added from the top level
# whenever tests or benchmarks are built.
#
# camctl_scenarios: the dynamic scenarios of thesis ch. 3 §4 (Fig. 16–19) with real Bullet
# worlds, the real DynamicPlanner and FollowManipulator: the analytic halls, moving blocks,
# the closing door, the avatar, the crossing and dash runs and their records. Used by
# bench_dynamic and tests/nodes/planning; headers included as "scenarios/X.h".
file(GLOB CAMCTL_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.cpp)
add_library(camctl_scenarios STATIC ${CAMCTL_SCENARIO_SOURCES})
target_include_directories(camctl_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(camctl_scenarios PUBLIC osgCamCtl camctl_core Threads::Threads
  PRIVATE camctl_warnings)
