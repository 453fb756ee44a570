# osgdb_serializers_osgcamctl: the .osgt/.osgb object wrappers of the osgCamCtl nodes
# (model: OSG's osgdb_serializers_osgshadow). When osgDB meets a class "osgCamCtl::X" it
# loads osgPlugins-<version>/osgdb_serializers_osgcamctl from its library path, so the
# module is built into ${PROJECT_BINARY_DIR}/lib/osgPlugins-<version> (put
# ${PROJECT_BINARY_DIR}/lib on OSG_LIBRARY_PATH, or push it onto osgDB's library path) and
# installed into the OSG plugin folder of the install prefix.
set(CAMCTL_OSG_PLUGIN_DIR osgPlugins-${OPENSCENEGRAPH_VERSION})
# An osgDB plugin module linking the node kit: built into the plugin folder of the build
# tree and installed into the install prefix's.
function(camctl_add_osgdb_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE osgCamCtl camctl_warnings)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/${CAMCTL_OSG_PLUGIN_DIR})
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/${CAMCTL_OSG_PLUGIN_DIR})
endfunction()

file(GLOB CAMCTL_SERIALIZER_SOURCES CONFIGURE_DEPENDS serializers/*.cpp)
camctl_add_osgdb_plugin(osgdb_serializers_osgcamctl ${CAMCTL_SERIALIZER_SOURCES})
# Where tests find the plugin in the build tree (the folder above osgPlugins-<version>).
set(CAMCTL_OSG_LIBRARY_DIR ${PROJECT_BINARY_DIR}/lib CACHE INTERNAL "osgDB library path of the build tree")

# osgdb_camroadmap: the ReaderWriter of roadmap files, so osgDB::readNodeFile("x.camroadmap")
# gives an osgCamCtl::RoadmapNode and writeNodeFile writes one (osgDB derives the module
# name from the extension). Same plugin folder as the serializers.
camctl_add_osgdb_plugin(osgdb_camroadmap camroadmap/ReaderWriterCamRoadmap.cpp)
