# camctl-ar (thesis ch. 5 §5): video in → marker → color references → render → balance →
# composite → video out. Everything but main.cpp is the library camctl_ar, so that the
# tests and bench/ar drive exactly this path. What it shares with the other programs (the
# card.json type, intrinsics, atomic output, progress, the demo object) is tools/common's.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(apriltag REQUIRED)
add_library(camctl_ar STATIC
  ArOptions.cpp ArPipeline.cpp ArRunner.cpp CardSampler.cpp MarkerDetector.cpp ObjectRenderer.cpp)
# Included by folder (#include "ar_app/ArPipeline.h"), as tools/common's headers are.
target_include_directories(camctl_ar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(camctl_ar PUBLIC osgCamCtl camctl_common ${OpenCV_LIBS} apriltag::apriltag
  PRIVATE camctl_warnings)

add_executable(camctl-ar main.cpp)
target_link_libraries(camctl-ar PRIVATE camctl_ar camctl_warnings)
install(TARGETS camctl-ar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The demo object (common/ToyModel.h) as a file for camctl-ar --model.
add_executable(camctl-make-ar-toy make_toy.cpp)
target_link_libraries(camctl-make-ar-toy PRIVATE camctl_common camctl_warnings)
install(TARGETS camctl-make-ar-toy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
