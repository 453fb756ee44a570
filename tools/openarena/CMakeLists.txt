# camctl-openarena: list, unpack and export OpenArena (Quake 3) maps as metre-scaled scenes.
add_executable(camctl-openarena main.cpp)
target_link_libraries(camctl-openarena PRIVATE osgCamCtl camctl_common camctl_warnings)
install(TARGETS camctl-openarena RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
