# Dynamic occluders as Bullet shapes (thesis ch. 3 §3.2, "Extended Path Smoothing",
# Fig. 12): camctl::Occluder (sphere, box, compound, mesh, any Bullet shape), its bounding
# sphere and exact segment test, the ray-cast occlusion maps that see the exact shapes, and
# the DynamicPlanner handing them to its map source.
camctl_add_test(test_occluders
  SOURCES OccluderTest.cpp OccluderMapsTest.cpp
  LIBS camctl_core Threads::Threads)
# OSG nodes as occluders (osgCamCtl/NodeOccluder.h) and the TransitionManipulator flying
# past one.
camctl_add_test(test_occluder_nodes
  SOURCES NodeOccluderTest.cpp
  LIBS osgCamCtl camctl_test_support Threads::Threads)
