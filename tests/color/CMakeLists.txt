# Color balancing (thesis ch. 5): color spaces, ΔE, kernels, the RBF field, the affine
# baseline, 3D LUTs and .cube files.
camctl_add_test(test_color
  SOURCES ColorSpaceTest.cpp DeltaETest.cpp RbfKernelTest.cpp ReferenceClustersTest.cpp
          ColorFieldTest.cpp AffineColorMapTest.cpp ColorLut3dTest.cpp FixedPointLut3dTest.cpp
          CubeFileTest.cpp
  LIBS camctl_core)
