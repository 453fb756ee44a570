# Color-checker datasets (thesis ch. 5 §2.2): CGATS and wb_presets.json readers on the real
# argyll-ref / darktable files, the camera model, and the kernel/ε evaluation.
camctl_add_test(test_colordata
  SOURCES ChartReadersTest.cpp CameraColorModelTest.cpp KernelEvaluationTest.cpp
  LIBS camctl_sim)
