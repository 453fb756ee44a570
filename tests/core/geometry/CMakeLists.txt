# camctl/geometry: triangle soups, the Bullet collision scene, parallelFor.
camctl_add_test(test_core_geometry
  SOURCES TriangleSoupTest.cpp CollisionSceneTest.cpp ParallelForTest.cpp
  LIBS camctl_core)
