# camctl-viewer: osgviewer with the camctl kit, for a person at a window (issue 16 item 3):
# osgviewer's handlers and cameras plus the kit's planned cameras, stereo, roadmap and color
# balance; windowed through osgViewer's X11 windowing, or headless through HeadlessContext
# (tools/common's FrameRenderer), with scripted events. camctl_viewer is linked only by the
# program and its tests (tests/tools/camctl-viewer).
add_library(camctl_viewer STATIC
  BalanceSource.cpp CameraPathRecorder.cpp EventScript.cpp HeadlessHud.cpp RoadmapSource.cpp SceneToggleHandler.cpp
  ViewerCameras.cpp ViewerOptions.cpp ViewerScene.cpp ViewerSession.cpp WindowCapture.cpp)
target_link_libraries(camctl_viewer PUBLIC osgCamCtl camctl_common PRIVATE camctl_warnings)

add_executable(camctl-viewer main.cpp)
target_link_libraries(camctl-viewer PRIVATE camctl_viewer camctl_warnings)
install(TARGETS camctl-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
