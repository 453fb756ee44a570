# libosgCamCtl: the OSG node kit (manipulators, rigs, passes, headless context). Its link
# interface is OSG + core: no OpenCV (osg::Image <-> cv::Mat is tools/common's ImageIO).
file(GLOB_RECURSE CAMCTL_NODES_SOURCES CONFIGURE_DEPENDS src/*.cpp)
camctl_add_library(osgCamCtl EXPORT camctlTargets HEADERS osgCamCtl SOURCES ${CAMCTL_NODES_SOURCES})
# GLSL files of shaders/ embedded as string literals (osgCamCtl/ShaderSource.h).
file(GLOB_RECURSE CAMCTL_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp
          -P ${PROJECT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  DEPENDS ${CAMCTL_SHADER_FILES} ${PROJECT_SOURCE_DIR}/shaders/EmbedShaders.cmake VERBATIM)
target_sources(osgCamCtl PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
target_include_directories(osgCamCtl SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(osgCamCtl PUBLIC camctl_core ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL OpenGL::EGL)
