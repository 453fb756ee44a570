# GoogleTest suite: one executable per part, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# camctl_add_test(name SOURCES... LIBS...): a gtest executable registered with ctest.
function(camctl_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main camctl_warnings)
  target_compile_definitions(${name} PRIVATE
    CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAMCTL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# tests/support: header-only helpers shared by the suites. camctl_test_support: running
# the tools as processes (ToolProcess.h), file helpers (TestFiles.h). camctl_test_plugins
# adds this build's osgDB plugins, built first and found through CAMCTL_OSG_LIBRARY_DIR,
# for the serializer and plugin tests (SerializerTest.h).
add_library(camctl_test_support INTERFACE)
target_include_directories(camctl_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
add_library(camctl_test_plugins INTERFACE)
target_link_libraries(camctl_test_plugins INTERFACE camctl_test_support)
if(TARGET osgdb_serializers_osgcamctl)
  add_dependencies(camctl_test_plugins osgdb_serializers_osgcamctl osgdb_camroadmap)
  target_compile_definitions(camctl_test_plugins INTERFACE
    CAMCTL_OSG_LIBRARY_DIR="${CAMCTL_OSG_LIBRARY_DIR}")
endif()

camctl_add_test(test_geometry SOURCES geometry/TriangleSoupTest.cpp geometry/CollisionSceneTest.cpp
  geometry/ParallelForTest.cpp
  LIBS camctl_core)
camctl_add_test(test_nodes SOURCES nodes/HeadlessContextTest.cpp nodes/SceneCollisionTest.cpp
  LIBS osgCamCtl)

# Each part's tests live in a subfolder with its own CMakeLists.txt (scenes, view, ...);
# support/ is added from the top level (the benchmarks use it too).
file(GLOB CAMCTL_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(REMOVE_ITEM CAMCTL_TEST_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/support)
foreach(dir ${CAMCTL_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
