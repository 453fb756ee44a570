# camctl_ar: the AR pipeline of thesis ch. 5 §5 — marker detection and pose (AprilTag, or a
# planar natural-feature target: ORB/AKAZE, homography, KLT), card
# sampling, the ColorTracker's references, the balanced object render, compositing and the
# threaded video run. camctl-ar (ar_app/) is its command line; bench_ar and the tests drive
# the same path through this library. Not installed: it builds on tools/common.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d features2d video)
find_package(apriltag REQUIRED)
file(GLOB CAMCTL_AR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(camctl_ar STATIC ${CAMCTL_AR_SOURCES})
target_include_directories(camctl_ar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(camctl_ar PUBLIC osgCamCtl camctl_common ${OpenCV_LIBS} apriltag::apriltag
  PRIVATE camctl_warnings)
