# The color node kit (thesis ch. 5 §3): ColorBalancePass rendered headless through
# HeadlessContext and compared with the CPU field, its serializer, and the camctl-balance
# CLI run as a real binary. Real photographs: the CC0 images of Debian's python3-skimage
# (skimage/data/*.png), found here at configure time; tests that need them are skipped
# when the package is absent.
set(CAMCTL_SKIMAGE_DATA_DIR "")
find_program(CAMCTL_DPKG dpkg)
if(CAMCTL_DPKG)
  execute_process(COMMAND ${CAMCTL_DPKG} -L python3-skimage OUTPUT_VARIABLE skimage_files
                  ERROR_QUIET RESULT_VARIABLE skimage_result)
  if(skimage_result EQUAL 0)
    string(REGEX MATCH "[^\n]*/skimage/data/astronaut\\.png" skimage_astronaut "${skimage_files}")
    if(skimage_astronaut)
      get_filename_component(CAMCTL_SKIMAGE_DATA_DIR ${skimage_astronaut} DIRECTORY)
    endif()
  endif()
endif()

set(colornodes_sources ColorBalancePassTest.cpp ColorBalanceSerializerTest.cpp)
# camctl_common: ImageIO (photographs as textures).
set(colornodes_libs osgCamCtl camctl_common ${OpenCV_LIBS} camctl_test_plugins)
if(TARGET camctl-balance)
  list(APPEND colornodes_sources CamctlBalanceTest.cpp)
  list(APPEND colornodes_libs camctl_balance)
endif()
camctl_add_test(test_colornodes SOURCES ${colornodes_sources} LIBS ${colornodes_libs})
target_compile_definitions(test_colornodes PRIVATE
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
if(TARGET camctl-balance)
  target_compile_definitions(test_colornodes PRIVATE CAMCTL_BALANCE="$<TARGET_FILE:camctl-balance>")
  add_dependencies(test_colornodes camctl-balance)
endif()
