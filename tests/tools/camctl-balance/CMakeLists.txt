# camctl-balance (thesis ch. 5 §3): the CLI run as a real binary, its correspondences and
# balancer, on synthetic images and real photographs (CAMCTL_SKIMAGE_DATA_DIR).
if(NOT TARGET camctl-balance)
  return()  # CAMCTL_BUILD_TOOLS=OFF
endif()
camctl_add_test(test_tools_camctl_balance SOURCES CamctlBalanceTest.cpp
  LIBS camctl_balance osgCamCtl camctl_common ${OpenCV_LIBS} camctl_test_data)
target_compile_definitions(test_tools_camctl_balance PRIVATE
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
camctl_test_runs_tool(test_tools_camctl_balance camctl-balance CAMCTL_BALANCE)
