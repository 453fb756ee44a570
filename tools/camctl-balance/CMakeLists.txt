# camctl-balance: color balancing of an image from sparse correspondences (thesis ch. 5),
# on the CPU (camctl::ColorField / ColorLut3d) or through osgCamCtl::ColorBalancePass.
# Everything but main.cpp is a library so the tests can check the pieces directly (only
# the program and its tests link it). The atomic image output is tools/common's FrameWriter.
add_library(camctl_balance STATIC BalanceOptions.cpp Balancer.cpp)
target_link_libraries(camctl_balance PUBLIC osgCamCtl camctl_common ${OpenCV_LIBS} PRIVATE camctl_warnings)

add_executable(camctl-balance main.cpp)
target_link_libraries(camctl-balance PRIVATE camctl_balance camctl_warnings)
install(TARGETS camctl-balance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
