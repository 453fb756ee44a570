# libFuzzer targets, one per file reader (CAMCTL_BUILD_FUZZERS; FuzzFlags.cmake has
# instrumented the whole build). scripts/fuzz.sh builds and runs them; ctest replays each
# committed corpus (fuzz/corpus/<target>/) once as a regression test.
#
# The readers in core are fuzzed through camctl_core. The others are compiled here from
# their own sources: linking camctl_levels, camctl_sim or camctl_common would build the OSG
# node kit and every tool helper (some 70 files under the sanitizers) for a few readers.
enable_testing()

# camctl_add_fuzzer(name MAX_LEN bytes [SOURCES files...] [LIBS libs...]): name.cpp plus
# SOURCES, linked with libFuzzer's main. MAX_LEN bounds fuzz.sh's inputs (a few times the
# largest seed: big enough to mutate, small enough to stay fast).
function(camctl_add_fuzzer name)
  cmake_parse_arguments(ARG "" "MAX_LEN" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE camctl_core ${ARG_LIBS} camctl_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_test(NAME ${name}_corpus
    COMMAND ${name} -runs=0 -rss_limit_mb=2048 -timeout=10 ${corpus})
  add_dependencies(camctl_fuzzers ${name})
  set_property(GLOBAL APPEND PROPERTY CAMCTL_FUZZERS "${name} ${ARG_MAX_LEN}")
endfunction()

# `ninja camctl_fuzzers` builds them all.
add_custom_target(camctl_fuzzers)

set(src ${PROJECT_SOURCE_DIR})
camctl_add_fuzzer(roadmap_file_fuzzer MAX_LEN 8192)
camctl_add_fuzzer(cube_file_fuzzer MAX_LEN 4096)
camctl_add_fuzzer(correspondence_files_fuzzer MAX_LEN 4096
  SOURCES ${src}/tools/common/CorrespondenceFiles.cpp
  LIBS opencv_core opencv_imgproc)
camctl_add_fuzzer(cgats_table_fuzzer MAX_LEN 8192 SOURCES ${src}/sim/src/CgatsTable.cpp)
camctl_add_fuzzer(white_balance_presets_fuzzer MAX_LEN 4096
  SOURCES ${src}/sim/src/WhiteBalancePresets.cpp ${src}/sim/src/JsonDocument.cpp
  LIBS nlohmann_json::nlohmann_json)
camctl_add_fuzzer(marker_card_fuzzer MAX_LEN 8192
  SOURCES ${src}/tools/common/MarkerCard.cpp ${src}/tools/common/OutputFiles.cpp
  LIBS nlohmann_json::nlohmann_json)
camctl_add_fuzzer(camera_path_fuzzer MAX_LEN 4096
  SOURCES ${src}/tools/common/CameraPath.cpp LIBS ${OPENSCENEGRAPH_LIBRARIES})
camctl_add_fuzzer(camera_intrinsics_fuzzer MAX_LEN 4096
  SOURCES ${src}/tools/common/CameraIntrinsics.cpp LIBS opencv_core)
camctl_add_fuzzer(bsp_file_fuzzer MAX_LEN 16384 SOURCES ${src}/levels/src/BspFile.cpp)
camctl_add_fuzzer(shader_scripts_fuzzer MAX_LEN 4096
  SOURCES ${src}/levels/src/ShaderScripts.cpp ${src}/levels/src/Pk3Archive.cpp
  LIBS PkgConfig::LIBZIP)

foreach(target correspondence_files_fuzzer marker_card_fuzzer camera_path_fuzzer
               camera_intrinsics_fuzzer)
  target_include_directories(${target} PRIVATE ${src}/tools)
  target_include_directories(${target} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS}
    ${OPENSCENEGRAPH_INCLUDE_DIRS})
endforeach()
target_include_directories(cgats_table_fuzzer PRIVATE ${src}/sim/include)
target_include_directories(white_balance_presets_fuzzer PRIVATE ${src}/sim/include ${src}/sim/src)
target_include_directories(bsp_file_fuzzer PRIVATE ${src}/levels/include)
target_include_directories(shader_scripts_fuzzer PRIVATE ${src}/levels/include ${src}/levels/src)

# The generator of the binary seeds (roadmap, .bsp); not run by the build.
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE camctl_core camctl_warnings)

# fuzz.sh reads the targets and their MAX_LEN from here.
get_property(fuzzers GLOBAL PROPERTY CAMCTL_FUZZERS)
list(JOIN fuzzers "\n" fuzzers)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt "${fuzzers}\n")
