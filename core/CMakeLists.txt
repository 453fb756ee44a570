# libcamctl_core: algorithms only (Eigen, Bullet, TBB) — no OSG, no GL.
file(GLOB_RECURSE CAMCTL_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(camctl_core ${CAMCTL_CORE_SOURCES})
add_library(camctl::camctl_core ALIAS camctl_core)
target_include_directories(camctl_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(camctl_core SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(camctl_core PUBLIC Eigen3::Eigen Threads::Threads TBB::tbb ${BULLET_LIBRARIES}
  PRIVATE $<BUILD_INTERFACE:camctl_warnings>)
set_target_properties(camctl_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS camctl_core EXPORT camctlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/camctl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
