# camctl_common: what the programs (tools/*, ar_app, bench) share. It is the only library a
# program links besides the kit (core, nodes, levels) and sim; no program links another
# program's library. Headers are included by folder: #include "common/ProgressBar.h".
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
# Video files (VideoFileReader, VideoFileWriter): FFmpeg's libraries (Debian 12: FFmpeg 5.1).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
file(GLOB CAMCTL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(camctl_common STATIC ${CAMCTL_COMMON_SOURCES})
target_include_directories(camctl_common PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_include_directories(camctl_common SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(camctl_common PUBLIC osgCamCtl camctl_levels camctl_core ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE PkgConfig::FFMPEG camctl_warnings)
set_target_properties(camctl_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
