# The dynamic scenarios of thesis ch. 3 §4 (Fig. 16–20) with real Bullet worlds, the real
# DynamicPlanner and the follow/spectator cameras, plus the bad inputs of dynamic planning
# (occluders larger than the level or blocking every route, targets leaving the roadmap, a
# planner stopped mid-search). The scenario code is the camctl_scenarios library
# (tests/support/scenarios), shared with bench_dynamic.
camctl_add_test(test_dynamic
  SOURCES DynamicScenariosTest.cpp DynamicBadInputTest.cpp
  LIBS osgCamCtl camctl_scenarios Threads::Threads)
