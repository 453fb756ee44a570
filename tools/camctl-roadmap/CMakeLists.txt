# camctl-roadmap: precomputes the visibility-aware roadmap of a scene (thesis ch. 3 §2.1),
# prints a roadmap file's Table 1 figures and renders its visualization headless. Scene
# loading, the camera's home position and the atomic PNG output are tools/common's (shared
# with camctl-view). Everything but main.cpp is a library so the tests check the option
# parsing in-process; only the program and its tests link it.
add_library(camctl_roadmap_cli STATIC RoadmapOptions.cpp RoadmapReport.cpp)
target_link_libraries(camctl_roadmap_cli PUBLIC camctl_common osgCamCtl
  PRIVATE camctl_warnings)

add_executable(camctl-roadmap main.cpp)
target_link_libraries(camctl-roadmap PRIVATE camctl_roadmap_cli camctl_warnings)
install(TARGETS camctl-roadmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
