# camctl-view: osgviewer-style headless renderer (images, image sequences, video; mono or
# stereo). Scene loading, rendering, camera paths, stereo and frame writing are
# tools/common's (shared with camctl-roadmap, camctl-balance and the benches); this folder
# holds the command line and the transition shot. camctl_view is linked only by the
# program and its tests (tests/tools/camctl-view).
add_library(camctl_view STATIC TransitionShot.cpp ViewOptions.cpp)
target_link_libraries(camctl_view PUBLIC osgCamCtl camctl_common PRIVATE camctl_warnings)

add_executable(camctl-view main.cpp)
target_link_libraries(camctl-view PRIVATE camctl_view camctl_warnings)
install(TARGETS camctl-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
