# camctl-make-marker-card OUTDIR: the printable AR marker card of media/marker (thesis ch. 5
# §5): AprilTags drawn by libapriltag, a ColorChecker patch grid and a CC0 photograph, with
# the equidistant color sampling positions and their digital reference colors in card.json.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(make-marker-card main.cpp CardArtwork.cpp SamplePlacement.cpp)
set_target_properties(make-marker-card PROPERTIES OUTPUT_NAME camctl-make-marker-card)
target_include_directories(make-marker-card SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(make-marker-card PRIVATE camctl_core camctl_sim camctl_common apriltag::apriltag apriltag::apriltag-utils
  opencv_core opencv_imgproc opencv_imgcodecs camctl_warnings)
install(TARGETS make-marker-card RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
