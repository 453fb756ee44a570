# GoogleTest suite: one executable per part, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# camctl_add_test(name SOURCES... LIBS...): a gtest executable registered with ctest. Its
# cases carry the label of the part they test, the first folder under tests/ (core, sim,
# nodes, levels, plugin, tools, ar, ar_app, examples), and the target camctl_tests_<label>
# builds that part's suites (scripts/asan.sh runs some parts only: ctest -L).
function(camctl_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main camctl_warnings)
  target_compile_definitions(${name} PRIVATE
    CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAMCTL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  file(RELATIVE_PATH part ${CMAKE_CURRENT_FUNCTION_LIST_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  string(REGEX REPLACE "/.*" "" part "${part}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${part})
  set_property(GLOBAL APPEND PROPERTY CAMCTL_TEST_PARTS ${part})
  set_property(GLOBAL APPEND PROPERTY CAMCTL_TESTS_${part} ${name})
endfunction()

# camctl_test_runs_tool(test tool MACRO): `test` runs the program `tool` as a process, built
# first, and finds it through the compile definition MACRO (its path). Without the tools
# (CAMCTL_BUILD_TOOLS=OFF) MACRO stays undefined and those cases fail, or skip where
# CAMCTL_OPTIONAL_TEST_DATA is ON (RequiredTestData.h).
function(camctl_test_runs_tool test tool macro)
  if(TARGET ${tool})
    target_compile_definitions(${test} PRIVATE ${macro}="$<TARGET_FILE:${tool}>")
    add_dependencies(${test} ${tool})
  endif()
endfunction()

# tests/support: header-only helpers shared by the suites. camctl_test_support: running
# the tools as processes (ToolProcess.h), file helpers (TestFiles.h), lock-step planner
# frames (PlannerLockStep.h, GatedMaps.h). camctl_test_data: for suites that need data
# sets or tools from outside (RequiredTestData.h), with CAMCTL_OPTIONAL_TEST_DATA. camctl_test_plugins
# adds this build's osgDB plugins, built first and found through CAMCTL_OSG_LIBRARY_DIR,
# for the serializer and plugin tests (SerializerTest.h).
add_library(camctl_test_support INTERFACE)
target_include_directories(camctl_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
add_library(camctl_test_data INTERFACE)
target_link_libraries(camctl_test_data INTERFACE camctl_test_support)
target_compile_definitions(camctl_test_data INTERFACE
  CAMCTL_OPTIONAL_TEST_DATA=$<BOOL:${CAMCTL_OPTIONAL_TEST_DATA}>)
add_library(camctl_test_plugins INTERFACE)
target_link_libraries(camctl_test_plugins INTERFACE camctl_test_data)
if(TARGET osgdb_serializers_osgcamctl)
  add_dependencies(camctl_test_plugins osgdb_serializers_osgcamctl osgdb_camroadmap)
  target_compile_definitions(camctl_test_plugins INTERFACE
    CAMCTL_OSG_LIBRARY_DIR="${CAMCTL_OSG_LIBRARY_DIR}")
endif()

# Real photographs: the CC0 images of Debian's python3-skimage (skimage/data/*.png), found
# here at configure time for the color tests (nodes/color, plugin, tools/camctl-balance);
# tests that need them fail when the package is absent (RequiredTestData.h).
set(CAMCTL_SKIMAGE_DATA_DIR "")
find_program(CAMCTL_DPKG dpkg)
if(CAMCTL_DPKG)
  execute_process(COMMAND ${CAMCTL_DPKG} -L python3-skimage OUTPUT_VARIABLE skimage_files
                  ERROR_QUIET RESULT_VARIABLE skimage_result)
  if(skimage_result EQUAL 0)
    string(REGEX MATCH "[^\n]*/skimage/data/astronaut\\.png" skimage_astronaut "${skimage_files}")
    if(skimage_astronaut)
      get_filename_component(CAMCTL_SKIMAGE_DATA_DIR ${skimage_astronaut} DIRECTORY)
    endif()
  endif()
endif()

# The suites mirror the source tree: tests/<folder> tests <folder> (tests/core/planning
# tests core/include/camctl/planning, tests/tools/camctl-view the program tools/camctl-view),
# one executable per folder, test_<folder with underscores>. support/ is added from the top
# level (the benchmarks use it too); consumer/ tests the installed package.
set(CAMCTL_TEST_DIRS
  core core/geometry core/planning core/stereo core/color
  sim
  nodes nodes/planning nodes/stereo nodes/color
  levels
  plugin
  tools/common tools/camctl-view tools/camctl-viewer tools/camctl-roadmap tools/camctl-balance tools/camctl-stereo
  tools/make-scenes tools/make-marker-card tools/make-sample-video
  ar ar_app
  examples
  consumer)
foreach(dir ${CAMCTL_TEST_DIRS})
  add_subdirectory(${dir})
endforeach()
get_property(parts GLOBAL PROPERTY CAMCTL_TEST_PARTS)
list(REMOVE_DUPLICATES parts)
foreach(part ${parts})
  get_property(suites GLOBAL PROPERTY CAMCTL_TESTS_${part})
  add_custom_target(camctl_tests_${part} DEPENDS ${suites})
endforeach()
