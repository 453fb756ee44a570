# One folder per tool, each with its own CMakeLists.txt (common/ is added by the top level).
file(GLOB CAMCTL_TOOL_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${CAMCTL_TOOL_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir MATCHES "/common$")
    add_subdirectory(${dir})
  endif()
endforeach()
