# Kernel and ε optimisation (thesis ch. 5 §2.2, Fig. 5, Table 1) on the synthetic
# color-checker dataset. Plain program: markdown on stdout, CSV + gnuplot script in --out.
add_executable(bench_color_epsilon main.cpp)
target_link_libraries(bench_color_epsilon PRIVATE camctl_sim camctl_common camctl_warnings)
if(CAMCTL_BUILD_TESTS)
  add_test(NAME bench_color_epsilon_smoke
    COMMAND bench_color_epsilon --frames 3 --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  # Table 1 with a number for every kernel's ε, and the files it names.
  set_tests_properties(bench_color_epsilon_smoke PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\\| shepard \\| \\(1\\+r\\)\\^-e \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\|.*\\| invquadric \\|.*curves: .*fig5_curves.csv")
  add_test(NAME bench_color_epsilon_rejects_bad_options
    COMMAND bench_color_epsilon --camera Canon)
  set_tests_properties(bench_color_epsilon_rejects_bad_options PROPERTIES
    PASS_REGULAR_EXPRESSION "^bench_color_epsilon: option '--camera': bad value 'Canon' \\(expected MAKER/MODEL\\)\n$")
endif()
