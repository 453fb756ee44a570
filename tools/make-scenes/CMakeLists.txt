# camctl-make-scenes: writes the sample scenes of media/scenes (see media/scenes/README.md).
add_executable(camctl-make-scenes
  main.cpp Mesh.cpp TownBuilder.cpp ArenaBuilder.cpp HouseBuilder.cpp WoodlandBuilder.cpp
  ValleyBuilder.cpp)
target_link_libraries(camctl-make-scenes PRIVATE osgCamCtl camctl_common camctl_warnings)
install(TARGETS camctl-make-scenes RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
