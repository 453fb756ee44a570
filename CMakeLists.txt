cmake_minimum_required(VERSION 3.22)
project(camctl VERSION 0.1.0 LANGUAGES CXX)

# camctl: camera control for OpenSceneGraph (see DESIGN.md for the layering).
option(CAMCTL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CAMCTL_BUILD_BENCH "Build the benchmarks" ON)
option(CAMCTL_BUILD_TOOLS "Build the command-line tools" ON)
option(CAMCTL_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; sanitizes the build)" OFF)
# Tests fail where their data sets or tools are missing (OpenArena maps, python3-skimage's
# photos, the AprilTag photos of scripts/install-deps.sh, tools or plugins not built); ON
# turns those failures into skips, for developers without the Debian packages.
option(CAMCTL_OPTIONAL_TEST_DATA "Skip, instead of failing, tests whose data or tools are missing" OFF)
# Shared by default: the osgDB wrapper plugin and the applications must share one copy of
# the node kit (its classes and their serializers are registered once per process).
option(BUILD_SHARED_LIBS "Build camctl_core and osgCamCtl as shared libraries" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# All executables (tools, tests, benchmarks) land in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)
# Installed tools and plugins find the installed libraries relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}:$ORIGIN/..")
include(CMakePackageConfigHelpers)
include(cmake/CamctlLibrary.cmake)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgUtil osgGA osgViewer)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(apriltag REQUIRED)  # markers (ch. 5 §5): apriltag::apriltag, apriltag::apriltag-utils
# Well-kept libraries instead of our own code: JSON, command lines, parallel loops, pk3 zips.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
# libzip through pkg-config: Debian's libzip-config.cmake needs the zipcmp tools installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)  # PkgConfig::LIBZIP

# Sanitizer builds (scripts/test.sh): "address,undefined" or "thread" instruments the whole
# tree, the libraries, plugins and programs the tests run included.
set(CAMCTL_SANITIZE "" CACHE STRING "Sanitizers for the whole build (address,undefined | thread)")
if(CAMCTL_SANITIZE)
  add_compile_options(-fsanitize=${CAMCTL_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CAMCTL_SANITIZE})
  set(CAMCTL_SANITIZER_LINK_FLAGS "-fsanitize=${CAMCTL_SANITIZE}")
endif()

# Warnings for the project's own code only (third-party headers are SYSTEM).
add_library(camctl_warnings INTERFACE)
target_compile_options(camctl_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(CAMCTL_BUILD_FUZZERS)
  include(fuzz/FuzzFlags.cmake)  # before the libraries: they are instrumented too
endif()
add_subdirectory(core)
# Simulation and data sets for benches, tests and media generators (not installed).
add_subdirectory(sim)
add_subdirectory(nodes)
add_subdirectory(levels)
add_subdirectory(plugin)
# What the programs share (tools, the AR app and the benchmarks).
add_subdirectory(tools/common)
add_subdirectory(ar)  # the AR pipeline library (camctl-ar, bench_ar, tests)
if(CAMCTL_BUILD_TOOLS)
  add_subdirectory(tools)
  add_subdirectory(ar_app)
endif()
# Windowed example programs and README.md's code blocks (compiled; tests/examples runs them).
add_subdirectory(examples)
# Test scenarios shared by the suites and the benchmarks (camctl_scenarios).
if(CAMCTL_BUILD_TESTS OR CAMCTL_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(CAMCTL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAMCTL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CAMCTL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Exported package: find_package(camctl) gives camctl::camctl_core, camctl::osgCamCtl and
# camctl::camctl_levels (the latter from its own export, camctlLevelsTargets).
install(EXPORT camctlTargets NAMESPACE camctl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/camctl)
configure_package_config_file(cmake/camctlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/camctlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/camctl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/camctlConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/camctlConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/camctlConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/camctl)
