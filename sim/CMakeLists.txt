# camctl_sim: simulation and data sets for the benches, tests and media generators — the
# camera color model, white-balance presets, CGATS/ColorChecker readers, the JPEG
# quantizer, kernel evaluation and ε search (thesis ch. 5 §2.2). Static and not
# installed: it is not part of the kit's API.
file(GLOB CAMCTL_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(camctl_sim STATIC ${CAMCTL_SIM_SOURCES})
target_include_directories(camctl_sim PUBLIC include)
target_link_libraries(camctl_sim PUBLIC camctl_core PRIVATE nlohmann_json::nlohmann_json
  camctl_warnings)
