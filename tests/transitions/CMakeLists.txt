# Visibility transition planning on the real sample scenes and an OpenArena level (thesis
# ch. 3 §2.2–2.3, Fig. 15 top): routes with a known answer and the path guarantees; the
# rasterized occlusion maps against a ray per pixel.
camctl_add_test(test_transitions SOURCES SceneTransitionsTest.cpp OcclusionRasterizerTest.cpp
  LIBS osgCamCtl camctl_levels)
