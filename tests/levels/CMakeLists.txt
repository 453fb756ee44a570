# camctl_levels, OpenArena levels: listing, unpacking into a temp cache, metre-scaled
# loading, the camctl-openarena CLI; BspRepair of the plugin's levels (and
# OpenArenaLevel::load handing out the mended level).
camctl_add_test(test_levels SOURCES OpenArenaLevelTest.cpp BspRepairTest.cpp BspSpawnPointsTest.cpp
  BspFileTest.cpp BspLevelGeometryTest.cpp ShaderScriptsTest.cpp BspRenderFilterTest.cpp
  BspTextureLookupTest.cpp BspLevelRoadmapTest.cpp
  LIBS camctl_levels camctl_test_data)
camctl_test_runs_tool(test_levels camctl-openarena CAMCTL_OPENARENA_TOOL)
