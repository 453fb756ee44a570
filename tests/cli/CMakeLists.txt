# The shared command-line conventions of the tools: common/CliApp (CLI11 with the camctl
# conventions) and the strict value parsers; CommandLine is the tokenizer the AR tools
# still use.
camctl_add_test(test_cli SOURCES CommandLineTest.cpp CliAppTest.cpp LIBS camctl_common)
