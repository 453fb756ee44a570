# Kernel and ε optimisation (thesis ch. 5 §2.2, Fig. 5, Table 1) on the synthetic
# color-checker dataset. Plain program: markdown on stdout, CSV + gnuplot script in --out.
add_executable(bench_color_epsilon main.cpp)
target_link_libraries(bench_color_epsilon PRIVATE camctl_sim camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  add_test(NAME bench_color_epsilon_smoke
    COMMAND bench_color_epsilon --frames 3 --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(bench_color_epsilon_smoke PROPERTIES TIMEOUT 300)
endif()
