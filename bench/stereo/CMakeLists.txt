# Stereo (thesis ch. 4): Table 2 content scaling matrix and per-frame solve cost.
add_executable(bench_stereo bench_stereo.cpp)
target_link_libraries(bench_stereo PRIVATE camctl_core camctl_warnings)
