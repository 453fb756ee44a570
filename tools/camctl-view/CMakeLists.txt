# camctl-view: osgviewer-style headless renderer (images, image sequences, video; mono or
# stereo). Everything but main.cpp is a library so that bench_view measures exactly this
# rendering path instead of a copy of it.
add_library(camctl_view STATIC
  CameraPath.cpp FrameRenderer.cpp FrameStats.cpp FrameWriter.cpp SceneLoader.cpp StereoView.cpp
  TransitionShot.cpp ViewOptions.cpp)
target_include_directories(camctl_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(camctl_view PUBLIC osgCamCtl camctl_levels ${OpenCV_LIBS} camctl_common camctl_stereo_args
  PRIVATE camctl_warnings)

add_executable(camctl-view main.cpp)
target_link_libraries(camctl-view PRIVATE camctl_view camctl_warnings)
install(TARGETS camctl-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
