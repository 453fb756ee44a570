# Included by the top level before any library when CAMCTL_BUILD_FUZZERS is ON: the whole
# build is instrumented, so the readers' libraries get the same sanitizers and coverage as
# the fuzzers (fuzz/CMakeLists.txt links libFuzzer's main into the fuzzers only).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CAMCTL_BUILD_FUZZERS needs clang (libFuzzer), not "
    "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# -O1 and line tables after the build type's flags, so they win (stacks name files and
# lines; full debug info would double the build); any UB aborts instead of printing.
add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)
# What a program linked against this build needs (tests/consumer builds one).
set(CAMCTL_SANITIZER_LINK_FLAGS "-fsanitize=address,undefined")
