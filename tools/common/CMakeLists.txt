# The command-line conventions shared by all camctl tools (option tokenizer, strict
# number parsing, one-line errors with exit status 2) and the media generators' output
# files (an output folder, files renamed into place on success).
add_library(camctl_cli STATIC CommandLine.cpp OutputFiles.cpp)
target_include_directories(camctl_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(camctl_cli PUBLIC camctl_core PRIVATE camctl_warnings)
set_target_properties(camctl_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
