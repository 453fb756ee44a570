# bench_video: encode and decode cost per frame of the programs' video I/O (tools/common
# VideoFileReader / VideoFileWriter on FFmpeg) at 1280x720 and 1920x1080, h264 presets vs
# mpeg4 (markdown table).
add_executable(bench_video bench_video.cpp)
target_link_libraries(bench_video PRIVATE camctl_common camctl_warnings)
target_compile_definitions(bench_video PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CAMCTL_BUILD_TESTS)
  # Smoke run only (benchmarks are not timed in CI): 3 frames of the sample at 64x48.
  add_test(NAME bench_video_smoke
    COMMAND bench_video --frames 3 --size 64x48 --presets veryfast)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_video_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "64x48 \\| mpeg4 q 3 \\| [0-9.]+ \\([0-9.]+\\) \\| [0-9.]+ \\([0-9.]+\\) \\| [0-9.]+ \\|")
endif()
