# camctl-make-sample-video: the simulated AR test video of thesis ch. 5 §5 — the marker
# card rendered with OSG (headless) and filmed by a simulated hand-held camera — with its
# per-frame ground truth (pose, intrinsics, camera color transfer, occlusion/highlight).
# The card.json reader, the intrinsics and the view matrix are tools/common's.
add_executable(make-sample-video
  main.cpp CardScene.cpp ClipScript.cpp HandShape.cpp SampleVideoOutput.cpp TruthCsv.cpp)
set_target_properties(make-sample-video PROPERTIES OUTPUT_NAME camctl-make-sample-video)
target_link_libraries(make-sample-video PRIVATE camctl_common camctl_sim osgCamCtl opencv_core
  opencv_imgproc opencv_imgcodecs opencv_videoio camctl_warnings)
target_include_directories(make-sample-video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
install(TARGETS make-sample-video RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
