# The shared command-line conventions of the tools: common/CliApp (CLI11 with the camctl
# conventions), the strict value parsers and runTool's one-line errors.
camctl_add_test(test_cli SOURCES ValueParsersTest.cpp CliAppTest.cpp LIBS camctl_common)
