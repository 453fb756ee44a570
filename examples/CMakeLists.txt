# Windowed example programs, one node of the kit each (like OSG's examples/osgshadow), and
# the code blocks of README.md as compiled sources (tests/examples runs them).
foreach(example osgcamctltransition osgcamctlfollow osgcamctlstereo osgcamctlbalance)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE osgCamCtl camctl_warnings)
  target_compile_definitions(${example} PRIVATE CAMCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

add_library(camctl_readme_snippets STATIC readme/AddCamctl.cpp readme/PlanWithoutOsg.cpp)
target_link_libraries(camctl_readme_snippets PUBLIC osgCamCtl PRIVATE camctl_warnings)
