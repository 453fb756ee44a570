# bench_ar: the AR figures of thesis ch. 5 §5 on a sample video with ground truth (color
# error of rbf/affine/none vs the true camera transfer, outlier precision/recall, tracking
# rate, fps with the stage breakdown). It drives camctl-ar's own library (ar_app).
if(NOT TARGET camctl_ar)
  message(STATUS "bench_ar skipped: it needs the tools (CAMCTL_BUILD_TOOLS=ON)")
  return()
endif()
add_executable(bench_ar bench_ar.cpp)
target_link_libraries(bench_ar PRIVATE camctl_ar camctl_sim camctl_warnings)
target_compile_definitions(bench_ar PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CAMCTL_BUILD_TESTS AND TARGET make-sample-video)
  # Smoke run only: a 4-frame 320x180 sample video made here, then the bench on it.
  set(smoke ${CMAKE_CURRENT_BINARY_DIR}/bench_ar_smoke.mp4)
  add_test(NAME bench_ar_smoke
    COMMAND sh -c "\"$1\" --card \"$3\" -o \"$4\" --frames 4 --size 320x180 --supersample 1 >/dev/null && \"$2\" \"$4\" --card \"$3\""
            sh $<TARGET_FILE:make-sample-video> $<TARGET_FILE:bench_ar>
            ${PROJECT_SOURCE_DIR}/media/marker/card.json ${smoke})
  set_tests_properties(bench_ar_smoke PROPERTIES TIMEOUT 300)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_ar_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "rbf field \\(normalized Shepard, CPU, float\\) \\| [0-9.]+ \\| [0-9.]+ \\|")
endif()
