# camctl-stereo: stereo parameters by hand (thesis ch. 4): solve (b, c_cvg) for a scene and
# target range, retarget content between displays (Table 2), map scene depths through
# eq. 10/4/11. StereoArguments (display and range values) is a library that camctl-view's
# --stereo options share.
add_library(camctl_stereo_args STATIC StereoArguments.cpp)
target_include_directories(camctl_stereo_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(camctl_stereo_args PUBLIC camctl_core camctl_common PRIVATE camctl_warnings)
set_target_properties(camctl_stereo_args PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(camctl-stereo main.cpp)
target_link_libraries(camctl-stereo PRIVATE camctl_stereo_args camctl_warnings)
install(TARGETS camctl-stereo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
