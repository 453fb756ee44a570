# camctl_sim, the color-checker datasets (thesis ch. 5 §2.2): CGATS and wb_presets.json
# readers on the real argyll-ref / darktable files, the camera color model (and its
# camera-settings CSV), and the kernel/ε evaluation.
camctl_add_test(test_sim
  SOURCES ChartReadersTest.cpp CameraColorModelTest.cpp KernelEvaluationTest.cpp
          CameraColorModelCsvTest.cpp
  LIBS camctl_sim)
