# The color node kit (thesis ch. 5 §3): ColorBalancePass rendered headless through
# HeadlessContext and compared with the CPU field, on synthetic grids and real photographs
# (CAMCTL_SKIMAGE_DATA_DIR, see tests/CMakeLists.txt).
# camctl_common: ImageIO (photographs as textures).
camctl_add_test(test_nodes_color SOURCES ColorBalancePassTest.cpp
  LIBS osgCamCtl camctl_common ${OpenCV_LIBS} camctl_test_data)
target_compile_definitions(test_nodes_color PRIVATE
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
