# libcamctl_levels: real game levels as scenes (Quake 3 BSP through OSG's bsp plugin):
# OpenArena's .pk3 archives read with libzip, the plugin's output repaired (BspRepair).
# Public: OSG applications may load levels. Headers: #include "osgCamCtl/levels/X.h".
file(GLOB CAMCTL_LEVELS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(camctl_levels ${CAMCTL_LEVELS_SOURCES})
add_library(camctl::camctl_levels ALIAS camctl_levels)
target_include_directories(camctl_levels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# libzip stays private: no libzip type appears in a public header.
target_link_libraries(camctl_levels PUBLIC osgCamCtl
  PRIVATE PkgConfig::LIBZIP $<BUILD_INTERFACE:camctl_warnings>)
set_target_properties(camctl_levels PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS camctl_levels EXPORT camctlLevelsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/osgCamCtl/levels DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/osgCamCtl)
# Its own export (camctlLevelsTargets.cmake), loaded by camctlConfig.cmake after the kit's.
install(EXPORT camctlLevelsTargets NAMESPACE camctl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/camctl)
