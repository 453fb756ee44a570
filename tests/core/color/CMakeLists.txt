# camctl/color (thesis ch. 5): color spaces, ΔE, kernels, the RBF field, the affine
# baseline, 3D LUTs and .cube files, and the color tracking of the AR application (§5):
# RANSAC on the affine model, trusted inliers and comeback points, on synthetic data.
camctl_add_test(test_core_color
  SOURCES ColorSpaceTest.cpp DeltaETest.cpp RbfKernelTest.cpp ReferenceClustersTest.cpp
          ColorFieldTest.cpp AffineColorMapTest.cpp ColorLut3dTest.cpp FixedPointLut3dTest.cpp
          CubeFileTest.cpp RansacAffineTest.cpp ColorTrackerTest.cpp
  LIBS camctl_core camctl_sim)  # camctl_sim: reproducible random colors
