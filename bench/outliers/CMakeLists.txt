# bench_outliers: replays bench_ar --samples dumps through camctl::ColorTracker (thesis
# ch. 5 §5.2 step 2) for the outlier precision / recall over many clips, in milliseconds.
if(NOT TARGET camctl_ar)
  message(STATUS "bench_outliers skipped: it needs the tools (CAMCTL_BUILD_TOOLS=ON)")
  return()
endif()
add_executable(bench_outliers bench_outliers.cpp)
target_link_libraries(bench_outliers PRIVATE camctl_ar camctl_warnings)
