# camctl-stereo: stereo parameters by hand (thesis ch. 4): solve (b, c_cvg) for a scene and
# target range, retarget content between displays (Table 2), map scene depths through
# eq. 10/4/11. The display and range values are tools/common's StereoArguments, which
# camctl-view's --stereo options share.
add_executable(camctl-stereo main.cpp)
target_link_libraries(camctl-stereo PRIVATE camctl_common camctl_warnings)
install(TARGETS camctl-stereo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
