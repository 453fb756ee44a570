# osgdb_serializers_osgcamctl: the .osgt/.osgb object wrappers of the osgCamCtl nodes
# (model: OSG's osgdb_serializers_osgshadow). When osgDB meets a class "osgCamCtl::X" it
# loads osgPlugins-<version>/osgdb_serializers_osgcamctl from its library path, so the
# module is built into ${PROJECT_BINARY_DIR}/lib/osgPlugins-<version> (put
# ${PROJECT_BINARY_DIR}/lib on OSG_LIBRARY_PATH, or push it onto osgDB's library path) and
# installed into the OSG plugin folder of the install prefix.
set(CAMCTL_OSG_PLUGIN_DIR osgPlugins-${OPENSCENEGRAPH_VERSION})
file(GLOB CAMCTL_SERIALIZER_SOURCES CONFIGURE_DEPENDS serializers/*.cpp)
add_library(osgdb_serializers_osgcamctl MODULE ${CAMCTL_SERIALIZER_SOURCES})
target_link_libraries(osgdb_serializers_osgcamctl PRIVATE osgCamCtl camctl_warnings)
set_target_properties(osgdb_serializers_osgcamctl PROPERTIES
  PREFIX ""
  OUTPUT_NAME osgdb_serializers_osgcamctl
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/${CAMCTL_OSG_PLUGIN_DIR})
install(TARGETS osgdb_serializers_osgcamctl
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/${CAMCTL_OSG_PLUGIN_DIR})
# Where tests find the plugin in the build tree (the folder above osgPlugins-<version>).
set(CAMCTL_OSG_LIBRARY_DIR ${PROJECT_BINARY_DIR}/lib CACHE INTERNAL "osgDB library path of the build tree")

# osgdb_camroadmap: the ReaderWriter of roadmap files, so osgDB::readNodeFile("x.camroadmap")
# gives an osgCamCtl::RoadmapNode and writeNodeFile writes one (osgDB derives the module
# name from the extension). Same plugin folder as the serializers.
add_library(osgdb_camroadmap MODULE camroadmap/ReaderWriterCamRoadmap.cpp)
target_link_libraries(osgdb_camroadmap PRIVATE osgCamCtl camctl_warnings)
set_target_properties(osgdb_camroadmap PROPERTIES
  PREFIX ""
  OUTPUT_NAME osgdb_camroadmap
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/${CAMCTL_OSG_PLUGIN_DIR})
install(TARGETS osgdb_camroadmap
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/${CAMCTL_OSG_PLUGIN_DIR})
