# The shared command-line conventions of the tools.
camctl_add_test(test_cli SOURCES CommandLineTest.cpp LIBS camctl_common)
