# camctl-ar (thesis ch. 5 §5): video in → marker → color references → render → balance →
# composite → video out. The pipeline is the library camctl_ar (ar/); this folder holds the
# program: its command line and main.
add_executable(camctl-ar main.cpp ArCommandLine.cpp)
target_include_directories(camctl-ar PRIVATE ${PROJECT_SOURCE_DIR})  # "ar_app/ArCommandLine.h"
target_link_libraries(camctl-ar PRIVATE camctl_ar camctl_warnings)
install(TARGETS camctl-ar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The demo object (common/ToyModel.h) as a file for camctl-ar --model.
add_executable(camctl-make-ar-toy make_toy.cpp)
target_link_libraries(camctl-make-ar-toy PRIVATE camctl_common camctl_warnings)
install(TARGETS camctl-make-ar-toy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
