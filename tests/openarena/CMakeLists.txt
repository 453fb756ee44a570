# OpenArena levels: listing, unpacking into a temp cache, metre-scaled loading, the CLI;
# BspRepair of the plugin's levels (and tools/common's SceneLoader reading them).
camctl_add_test(test_openarena SOURCES OpenArenaLevelTest.cpp BspRepairTest.cpp
  LIBS osgCamCtl camctl_common camctl_test_support)
if(TARGET camctl-openarena)
  target_compile_definitions(test_openarena PRIVATE
    CAMCTL_OPENARENA_TOOL="$<TARGET_FILE:camctl-openarena>")
  add_dependencies(test_openarena camctl-openarena)
endif()
