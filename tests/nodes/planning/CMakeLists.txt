# The camera-planning node kit (thesis ch. 3): RoadmapNode and its visualization rendered
# headless (§2.1, Fig. 2/3); the GPU occlusion maps (OcclusionMapRenderer, synchronous and
# queued), the motion profile and the TransitionManipulator flying planned paths in a
# headless viewer (§2.2-2.3, §3.1); OSG nodes as occluders (NodeOccluder) and the
# TransitionManipulator flying past one; the follow and spectator cameras (§4.2-4.3, §3.4)
# driven frame by frame in the divided hall; visibility transition planning on the real
# sample scenes and an OpenArena level (Fig. 15 top) with the rasterized occlusion maps
# against a ray per pixel; and the dynamic scenarios of §4 (Fig. 16–20) with real Bullet
# worlds and their bad inputs. The scenario code is the camctl_scenarios library
# (tests/support/scenarios), shared with bench_dynamic.
camctl_add_test(test_nodes_planning
  SOURCES RoadmapNodeTest.cpp
          MotionProfileTest.cpp OcclusionMapRendererTest.cpp TransitionManipulatorTest.cpp
          PlannedCameraManipulatorTest.cpp
          NodeOccluderTest.cpp
          FollowManipulatorTest.cpp SpectatorManipulatorTest.cpp
          SceneTransitionsTest.cpp OcclusionRasterizerTest.cpp
          DynamicScenariosTest.cpp DynamicBadInputTest.cpp
  LIBS osgCamCtl camctl_levels camctl_scenarios camctl_test_data Threads::Threads)
