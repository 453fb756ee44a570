# libcamctl_levels: real game levels as scenes (Quake 3 BSP through OSG's bsp plugin):
# OpenArena's .pk3 archives read with libzip, the plugin's output repaired (BspRepair).
# Public: OSG applications may load levels. Headers: #include "osgCamCtl/levels/X.h".
file(GLOB CAMCTL_LEVELS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
camctl_add_library(camctl_levels EXPORT camctlLevelsTargets HEADERS osgCamCtl/levels
  HEADER_DESTINATION osgCamCtl SOURCES ${CAMCTL_LEVELS_SOURCES})
# libzip stays private: no libzip type appears in a public header.
target_link_libraries(camctl_levels PUBLIC osgCamCtl PRIVATE PkgConfig::LIBZIP)
# Its own export (camctlLevelsTargets.cmake), loaded by camctlConfig.cmake after the kit's.
install(EXPORT camctlLevelsTargets NAMESPACE camctl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/camctl)
