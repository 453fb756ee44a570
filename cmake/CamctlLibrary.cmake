# camctl_add_library(NAME EXPORT <export> HEADERS <folder> [HEADER_DESTINATION <dir>]
#                    SOURCES <files>...)
# An installed library of the kit (core, nodes, levels): alias camctl::NAME, include/ as its
# public header root, versioned (SOVERSION = major), the project's warnings, and installed
# with include/<folder> (under HEADER_DESTINATION inside the include directory) into the
# export set <export>.
function(camctl_add_library name)
  cmake_parse_arguments(ARG "" "EXPORT;HEADERS;HEADER_DESTINATION" "SOURCES" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  add_library(camctl::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:camctl_warnings>)
  set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS ${name} EXPORT ${ARG_EXPORT}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/${ARG_HEADERS}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${ARG_HEADER_DESTINATION})
endfunction()
