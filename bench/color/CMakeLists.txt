# Color balancing benchmarks (thesis ch. 5 §2–3, Fig. 9; issue 7 "Figures"): held-out error
# per camera effect against the affine baseline, OpenCV ccm and a root-polynomial peer,
# solve time vs n, field vs LUT apply (bench_color); ColorBalancePass frame time
# (bench_color_pass). Plain programs, markdown out.
add_executable(bench_color ColorBench.cpp ColorPeers.cpp BenchTiming.cpp SyntheticColors.cpp
  HeldOutErrors.cpp SolveTimes.cpp BuildAndApply.cpp LutAccuracy.cpp FrameApply.cpp)
# osgCamCtl: ColorBalancePass::bakeLut, the LUT the pass uploads (its must-check row).
target_link_libraries(bench_color PRIVATE camctl_sim camctl_common camctl_warnings)
# OpenCV's cv::ccm::ColorCorrectionModel is in the contrib module mcc (Debian
# libopencv-contrib-dev): the ccm rows are built only where it is installed.
find_package(OpenCV 4 QUIET COMPONENTS core mcc)
if(OpenCV_FOUND AND TARGET opencv_mcc)
  target_compile_definitions(bench_color PRIVATE CAMCTL_HAVE_OPENCV_CCM=1)
  target_link_libraries(bench_color PRIVATE opencv_core opencv_mcc)
  message(STATUS "bench_color: OpenCV ccm (mcc module) found")
else()
  message(STATUS "bench_color: OpenCV mcc module not found, ccm peers left out")
endif()

add_executable(bench_color_pass BalancePassBench.cpp)
target_link_libraries(bench_color_pass PRIVATE camctl_common camctl_warnings)

if(CAMCTL_BUILD_TESTS)
  # Smoke runs only (benchmarks are not timed in CI).
  add_test(NAME bench_color_smoke COMMAND bench_color --quick)
  add_test(NAME bench_color_pass_smoke COMMAND bench_color_pass --quick)
  # The smoke run passes on its table, with numbers in it (not on the exit code alone).
  set_tests_properties(bench_color_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "\\| RBF shepard, [^|]+ \\| [0-9.]+ / [0-9.]+ \\|")
  set_tests_properties(bench_color_pass_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "Field mode, Shepard, 10 references \\| [0-9.]+ \\|")
endif()
